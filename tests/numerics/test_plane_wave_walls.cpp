// A free-slip (frictionless, tension-free) wall in compression is a symmetry plane, and a
// contact between two bodies of one material carries a plane wave as a bonded interface does:
// the plane compressive wave of a 1D-strain strip must come out exactly, whatever the walls
// and interfaces along it (issue: free-slip walls distort a plane wave). The exact answer is
// the uniaxial-strain impact of plane_wave_strip.hpp; the issue asks for stress and velocity
// within 0.5 %, fields uniform across the strip, arrival within one spacing and the error
// falling with refinement, at 5 and 20 rows, elastic and elastic–plastic, planar and a rod in
// a free-slip tube.
//
// What makes this hold (method.md "Contact SPH", "Boundaries and interfaces"):
//   - the frictionless contact in the interface frame (frictionless_contact.hpp; the
//     pair-frame rule gave −5..−13 % plateaus and 34–64 % spreads);
//   - the partner pass of the gradients (gradient_pass.cpp): a particle on a free-slip wall or
//     on a contact of one material takes its images / the other body into its gradient
//     stencil (without it the wall rows had one-sided stencils: elastic–plastic strips −0.8..
//     −1.8 % on the plateau and 5.8–6.7 % off at the wall rows, 22–28 % in the tube, the
//     5-row tube 8.6 %, the 5-row strip's error growing from Δ = 10 to 5 µm);
//   - the partners' velocity less only the slip that is there (frictionless::shear_free_slip):
//     with the one-sided ∂v_T/∂N and the two sides' mean prediction, a front along the wall
//     read as slip and the 20-row wall rows sat 0.5–0.8 % low (free slip spread 0.73 %, tube
//     1.12 %);
//   - a colour gradient per other body where interfaces meet (PairInputs::body_colour,
//     frictionless::interface_colour): with one colour for all other bodies, the target rows
//     where the flyer meets both halves of a split target took a normal between the impact
//     face's and the split's, and the split target was 2.5 % off (spread 2.7–3.2 %).
//
// Measured (MUSCL; plateau 12..40 Δ behind the impact face at 60 Δ/c_L, elastic–plastic
// 12 Δ .. 15 Δ behind the plastic front at 125 Δ/c_L; "max" = worst particle of σ_xx and v_x,
// "spread" = worst column's max − min of σ_xx across the strip, both / exact):
//   elastic, free slip   5 rows    plateau +0.05 %, max 0.12 %, spread 0.11 %, arrival 0.66 Δ
//                        20 rows   +0.07 %, max 0.15 %, spread 0.21 %, arrival 0.64 Δ
//   elastic, tube        5 rows    +0.09 %, max 0.21 %, spread 0.24 %, arrival 0.66 Δ
//                        20 rows   +0.09 %, max 0.31 %, spread 0.36 %, arrival 0.64 Δ
//   elastic, split       5 rows    +0.00 %, max 0.14 %, spread 0.16 %, arrival 0.73 Δ
//                        20 rows   +0.06 %, max 0.15 %, spread 0.23 %, arrival 0.65 Δ
//   elastic–plastic, free slip, tube and split, 5 and 20 rows: plateau ≤ 0.03 %, max ≤ 0.08 %,
//                        spread ≤ 0.07 %, precursor (max |σ/σ_HEL − 1| between the fronts)
//                        0.78–0.89 %, plastic front 0.83–0.85 Δ/c_B
//   symmetry planes (the reference): max ≤ 0.12 %, spread 0, precursor 0.76 %
// Tolerances: the 0.5 % (mean, max, spread) and one spacing (arrival) in every case.
// The precursor's plateau is short and rings behind the front with any wall (the symmetry
// planes' 0.76 %): bound 1 %, and the plastic front within the one spacing.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "plane_wave_strip.hpp"

namespace shard {
namespace {

using namespace shard::testing;

struct Bounds {
  double mean = 0.005;    // plateau means of σ_xx and v_x
  double max = 0.005;     // every plateau particle, σ_xx and v_x
  double spread = 0.005;  // across the strip
  double arrival = 1.0;   // the (elastic) front's half amplitude, in spacings: the one
};

struct Config {
  std::string name;
  Geometry geometry;
  StripWalls walls;
  bool split, plastic;
  int rows;
  Bounds bounds = {};
};

// Lengths and times in cells and cell transits, scaled by `refine` at fixed metres.
StripSpec spec(const Config& c, double refine = 1.0) {
  StripSpec p;
  p.geometry = c.geometry;
  p.walls = c.walls;
  p.split = c.split;
  p.plastic = c.plastic;
  p.rows = c.rows;
  p.dx = 10e-6 / refine;
  p.plateau0 = 12 * refine;
  if (c.plastic) {
    // c_B/c_L = 0.707: at 125 Δ/c_L the fronts are 37 Δ apart, the precursor plateau between
    // them 12 Δ clear of both; the flyer's rear release reaches the impact face at 130 Δ/c_L.
    p.flyer_cells = static_cast<int>(65 * refine);
    p.target_cells = static_cast<int>(130 * refine);
    p.t_end = 125 * refine;
    p.gauge = 50 * refine;
  } else {
    p.flyer_cells = static_cast<int>(40 * refine);
    p.target_cells = static_cast<int>(80 * refine);
    p.t_end = 60 * refine;
    p.gauge = 30 * refine;
    p.plateau1 = 40 * refine;
  }
  return p;
}

class PlaneWaveWalls : public ::testing::TestWithParam<Config> {};

TEST_P(PlaneWaveWalls, ExactAcrossTheStrip) {
  const Config& c = GetParam();
  const StripResult r = run_strip(spec(c));
  std::printf("%s: plateau sxx %+.3f %%, vx %+.3f %%; max |sxx| %.3f %%, |vx| %.3f %%, spread %.3f %%, "
              "arrival %.2f dx; precursor %.3f %%, plastic arrival %.2f dx\n",
              c.name.c_str(), 100 * r.sxx, 100 * r.vx, 100 * r.sxx_max, 100 * r.vx_max, 100 * r.across,
              r.arrival, 100 * r.precursor, r.plastic_arrival);
  EXPECT_LT(std::fabs(r.sxx), c.bounds.mean);
  EXPECT_LT(std::fabs(r.vx), c.bounds.mean);
  EXPECT_LT(r.sxx_max, c.bounds.max);
  EXPECT_LT(r.vx_max, c.bounds.max);
  EXPECT_LT(r.across, c.bounds.spread);
  EXPECT_LT(r.arrival, c.bounds.arrival);
  if (c.plastic) {
    EXPECT_LT(r.precursor, 0.01);
    EXPECT_LT(r.plastic_arrival, 1.0);
  }
}

const Geometry P = Geometry::planar, A = Geometry::axisymmetric;
const StripWalls FS = StripWalls::free_slip, SYM = StripWalls::symmetry;

INSTANTIATE_TEST_SUITE_P(
    Strips, PlaneWaveWalls,
    ::testing::Values(
        // Between two free-slip walls, and a rod in a free-slip tube (the wall at y = R).
        Config{"free_slip_5", P, FS, false, false, 5}, Config{"free_slip_20", P, FS, false, false, 20},
        Config{"tube_5", A, FS, false, false, 5}, Config{"tube_20", A, FS, false, false, 20},
        Config{"plastic_free_slip_5", P, FS, false, true, 5}, Config{"plastic_free_slip_20", P, FS, false, true, 20},
        Config{"plastic_tube_5", A, FS, false, true, 5}, Config{"plastic_tube_20", A, FS, false, true, 20},
        // A target of two bodies of one material, split along the wave.
        Config{"split_5", P, FS, true, false, 5}, Config{"split_20", P, FS, true, false, 20},
        Config{"plastic_split_5", P, FS, true, true, 5}, Config{"plastic_split_20", P, FS, true, true, 20},
        // The references: the same strips between symmetry planes.
        Config{"symmetry_5", P, SYM, false, false, 5}, Config{"symmetry_tube_20", A, SYM, false, false, 20},
        Config{"plastic_symmetry_5", P, SYM, false, true, 5}),
    [](const ::testing::TestParamInfo<Config>& i) { return i.param.name; });

// The error falls with refinement: the L1 error of σ_xx over the target against the exact
// step (plane_wave_strip.hpp) at Δ = 20, 10, 5 µm, lengths and times fixed in metres. A
// captured shock front is smeared over a fixed number of particles, so L1 ∝ Δ^p with p ≤ 1;
// measured p = 0.70, 0.68 between free-slip walls, 0.69, 0.68 for the split target
// (symmetry planes: 0.69, 0.68), and the worst plateau particle 1.00 → 0.12 → 0.085 % (split
// 1.14 → 0.14 → 0.076 %; symmetry planes 0.69 → 0.12 → 0.09 %). Without the partner pass the
// 5-row strip gave 0.68 then −0.67 (and the split target blew up at 5 µm). Bound: p > 0.5 and
// the worst plateau particle lower at each refinement, and the plateau mean within the
// issue's 0.5 % at each Δ.
class Refinement : public ::testing::TestWithParam<Config> {};

TEST_P(Refinement, ErrorFallsWithRefinement) {
  double prev = 0.0, prev_max = 0.0;
  for (const double refine : {0.5, 1.0, 2.0}) {
    const StripResult r = run_strip(spec(GetParam(), refine));
    std::printf("%s dx = %.0f um: L1 %.5f, plateau %+.3f %%, max %.3f %%\n", GetParam().name.c_str(),
                10.0 / refine, r.l1, 100 * r.sxx, 100 * r.sxx_max);
    EXPECT_LT(std::fabs(r.sxx), 0.005);
    if (prev > 0.0) {
      const double order = std::log2(prev / r.l1);
      std::printf("  order %.2f\n", order);
      EXPECT_GT(order, 0.5);
      EXPECT_LT(r.sxx_max, prev_max);
    }
    prev = r.l1;
    prev_max = r.sxx_max;
  }
}

INSTANTIATE_TEST_SUITE_P(Strips, Refinement,
                         ::testing::Values(Config{"free_slip_5", P, FS, false, false, 5},
                                           Config{"split_5", P, FS, true, false, 5},
                                           Config{"symmetry_5", P, SYM, false, false, 5}),
                         [](const ::testing::TestParamInfo<Config>& i) { return i.param.name; });

}  // namespace
}  // namespace shard
