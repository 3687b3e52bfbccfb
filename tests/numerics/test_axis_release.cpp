// Shard's axis against an independent answer: a pressurised cylinder released at its
// surface, in an axisymmetric slab between symmetry planes, against the radial Lagrangian
// reference (axis_release.hpp, radial_reference.hpp; the reference is checked against the
// exact breathing mode and for self-convergence in test_radial_reference.cpp). The release
// converges on the axis and turns to radial tension there: the axis treatment (mirror
// images, the 1/y hoop terms) decides σ_rr, σ_θθ and v_r where the wave focuses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "axis_release.hpp"

namespace shard::testing {
namespace {

std::vector<ReleaseResult> run_resolutions(double taper, double yield, const char* what) {
  std::vector<ReleaseResult> out;
  for (int n : {20, 40, 80}) {
    ReleaseSpec p;
    p.particles = n;
    p.taper = taper;
    p.yield = yield;
    p.samples = 90;  // every 0.02 R/c_L: the axis peak to a few per cent of its width
    p.reference_cells = 2000;
    const ReleaseResult r = run_release(p);
    std::printf("%s, %d across R: mean |Δ|/P0 near the axis (r < R/4) σ_rr %.4f σ_θθ %.4f "
                "v_r %.4f (max %.3f %.3f %.3f); first row σ_rr %.4f; whole cylinder σ_rr "
                "%.4f; axis peak σ_rr/P0 Shard %.4f at t c_L/R = %.2f, reference %.4f at "
                "%.2f; row spread %.1e\n",
                what, n, r.l1_rr, r.l1_tt, r.l1_v, r.max_rr, r.max_tt, r.max_v, r.l1_first_rr,
                r.l1_all_rr, r.peak_shard, r.t_peak_shard, r.peak_ref, r.t_peak_ref,
                r.roundness);
    // The slab is axially uniform: its walls are exact mirrors (round-off, observed ≤ 4e-13).
    EXPECT_LT(r.roundness, 1e-11) << what << " N = " << n;
    out.push_back(r);
  }
  return out;
}

class TaperedRelease : public ::testing::TestWithParam<double> {};

TEST_P(TaperedRelease, ConvergesToTheReferenceOnAndNearTheAxis) {
  const double Y = GetParam();
  const std::vector<ReleaseResult> r =
      run_resolutions(0.25, Y, Y > 0 ? "elastic-plastic, taper R/4" : "elastic, taper R/4");
  // Observed (20, 40, 80 particles across R): the mean errors of σ_rr, σ_θθ and v_r near
  // the axis fall by 0.49–0.59 from 20 to 40 and by 0.35–0.42 from 40 to 80 (rates 0.76–1.5),
  // elastic and elastic–plastic. Asserted: each falls by at least 0.8 and then 0.6 (rates
  // ≥ 0.3 and ≥ 0.7), and at 80 is below 0.025 P0 (the first-order extrapolation of the
  // 40-particle errors, ≤ 0.0453, is 0.023; observed ≤ 0.0166).
  auto falls = [&](double ReleaseResult::*e, const char* name) {
    EXPECT_LT(r[1].*e, 0.8 * (r[0].*e)) << name;
    EXPECT_LT(r[2].*e, 0.6 * (r[1].*e)) << name;
    EXPECT_LT(r[2].*e, 0.025) << name;
  };
  falls(&ReleaseResult::l1_rr, "sigma_rr");
  falls(&ReleaseResult::l1_tt, "sigma_tt");
  falls(&ReleaseResult::l1_v, "v_r");
  // The first row (y = Δ/2) alone: observed 0.12 → 0.074 → 0.027 (elastic), 0.095 → 0.057 →
  // 0.026 (plastic); asserted falling and below 0.04 at 80.
  EXPECT_LT(r[1].l1_first_rr, r[0].l1_first_rr);
  EXPECT_LT(r[2].l1_first_rr, r[1].l1_first_rr);
  EXPECT_LT(r[2].l1_first_rr, 0.04);
  // The peak radial tension on the axis (first row) converges on the reference's: observed
  // −24 %, −10 %, +0.2 % (elastic) and −15 %, −13 %, −5.6 % (plastic: the error halves from
  // 40 to 80, so 8 % bounds it at 80 with margin). Asserted: at 80 within 8 % and at most half
  // the 20-particle error. Shard is not above the reference: no spurious axis tension.
  auto peak_error = [](const ReleaseResult& x) { return x.peak_shard / x.peak_ref - 1; };
  EXPECT_LT(std::fabs(peak_error(r[2])), 0.08);
  EXPECT_LT(std::fabs(peak_error(r[2])), 0.5 * std::fabs(peak_error(r[0])));
  for (const ReleaseResult& x : r) EXPECT_LT(peak_error(x), 0.02);
}

std::string strength_name(const ::testing::TestParamInfo<double>& p) {
  return p.param > 0 ? "ElasticPlastic" : "Elastic";
}
INSTANTIATE_TEST_SUITE_P(Strength, TaperedRelease, ::testing::Values(0.0, 40e6), strength_name);

TEST(SharpRelease, AxisTensionGrowsWithResolutionAndStaysBelowTheReference) {
  // A uniform P0 released at once: the continuum answer is unbounded at the axis at
  // t = R/c_L (axis_release.hpp), so the axis peak is set by the front's sharpness. Observed:
  // Shard's peak 2.56, 3.14, 3.96 P0 at 20, 40, 80 particles across R (×1.23–1.26 per
  // doubling), below the sharper 2000-cell reference at the same radius (4.9–6.8 P0);
  // the mean error near the axis falls by 0.65–0.67 per doubling. Asserted: the peak grows
  // by > 1.1 per doubling and stays below the reference's; the error falls by < 0.8.
  const std::vector<ReleaseResult> r = run_resolutions(0.0, 0.0, "elastic, sharp");
  for (std::size_t k = 0; k < r.size(); ++k) {
    EXPECT_GT(r[k].peak_shard, 1.0);
    EXPECT_LT(r[k].peak_shard, r[k].peak_ref);
    if (k > 0) {
      EXPECT_GT(r[k].peak_shard, 1.1 * r[k - 1].peak_shard);
      EXPECT_LT(r[k].l1_rr, 0.8 * r[k - 1].l1_rr);
    }
  }
}

}  // namespace
}  // namespace shard::testing
