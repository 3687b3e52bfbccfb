// The simulation driver: scene state plus the two-stage predictor–corrector of method.md §8.
#include "shard/simulation/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

#include "shard/integration/advance_state.hpp"
#include "shard/integration/time_step.hpp"
#include "shard/interaction/contact_gap.hpp"
#include "shard/interaction/nonlocal_average.hpp"
#include "shard/interaction/rates.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/parallel/contact_gap_ranks.hpp"
#include "shard/parallel/gather.hpp"
#include "shard/parallel/particle_cost.hpp"
#include "shard/simulation/neighbour_schedule.hpp"
#include "shard/simulation/reach.hpp"
#include "shard/simulation/scene_builder.hpp"
#include "shard/simulation/stage.hpp"

namespace shard {


struct Simulation::Impl {
  Kernel kernel;
  RateStage stage;      // neighbours, images, pair inputs and passes (stage.hpp)
  Rates rates;          // at the stage state being evaluated
  ParticleStore start;  // owned state at tⁿ (the committed state)
  double h;
  Reach reach;  // where particles may be (health check; reach.hpp)
  ContactGap gap;
  NeighbourSchedule schedule;  // when to rebuild the lists (neighbour_schedule.hpp)
  std::unique_ptr<parallel::Domain> domain;  // several ranks only (parallel/domain.hpp)
  NonlocalAverage nonlocal;                  // bodies with a damage length (nonlocal_average.hpp)
  std::vector<double> q_bar;                 // its averaged damage drivers, by owned row

  Impl(const Case& c, double h_)
      : kernel(c.numerics.kernel, h_),
        stage(interaction_options(c), kernel, c.scene.geometry, c.walls),
        h(h_),
        reach(c),
        gap{c.numerics.contact_gap, c.scene.spacing, c.scene.geometry == Geometry::axisymmetric},
        schedule(kSkin * h_, fastest_plane(stage.images().planes()),
                 plane_normals(stage.images().planes())) {}

  // Skin of the neighbour lists, in units of h [choice, measured with bench_scenes on the
  // glass-rod pair]: the pair pass reads only the entries within the support (the gradient
  // pass sorts them out), so a skin costs only in the gradient pass and the build. At 0.1 h
  // the lists were rebuilt every second step (the rods move 0.036 Δ per step) and the rebuild
  // took 14 % of the step; at 0.3 h, every tenth step and 3–5 %, with 36 listed slots per
  // particle instead of 28.
  static constexpr double kSkin = 0.3;
  // The image planes (the axis and the walls) for the schedule: their normals and the fastest.
  static std::vector<Vec2> plane_normals(const std::vector<MirrorPlane>& planes) {
    std::vector<Vec2> n;
    for (const MirrorPlane& p : planes) n.push_back(p.normal);
    return n;
  }
  static double fastest_plane(const std::vector<MirrorPlane>& planes) {
    double v = 0;
    for (const MirrorPlane& p : planes) v = std::max(v, p.velocity.norm());
    return v;
  }
};

Simulation::Simulation(const Case& c, parallel::Communicator comm) : comm_(comm), case_(c) {
  materials_ = build_materials(case_);
  build_particles(case_, materials_, store_, bodies_);
  probes_ = build_probes(case_, store_, bodies_);
  global_particles_ = store_.n_owned;
  const double h = case_.numerics.h_over_spacing * case_.scene.spacing;
  impl_ = std::make_unique<Impl>(case_, h);
  std::vector<double> lengths;
  for (const Material& m : materials_) lengths.push_back(m.damage_length());
  impl_->nonlocal = NonlocalAverage(std::move(lengths));
  impl_->start = store_;
  if (!comm_.serial()) impl_->domain = std::make_unique<parallel::Domain>(comm_);
  dt0_ = next_dt();
}

Simulation::~Simulation() = default;

double Simulation::next_dt() const {
  Rates none;
  const double dt = stable_time_step(store_, none, impl_->h, case_.numerics.cfl).dt;
  return distributed() ? comm_.min(dt) : dt;  // the minimum is exact: any rank count agrees
}

bool Simulation::distributed() const { return impl_->domain && impl_->domain->distributed(); }

parallel::DomainStats Simulation::domain_stats() const {
  return impl_->domain ? impl_->domain->stats() : parallel::DomainStats{};
}

void Simulation::set_balance(parallel::Balance b) {
  if (impl_->domain) impl_->domain->set_balance(b);
}

void Simulation::distribute() {
  Impl& im = *impl_;
  if (!im.domain || im.domain->distributed()) return;
  im.domain->distribute(store_);
}

std::size_t Simulation::neighbour_builds() const { return impl_->schedule.builds(); }
std::size_t Simulation::interaction_bytes() const { return impl_->stage.bytes(); }
NeighbourStats Simulation::neighbour_stats() const { return impl_->stage.stats(); }
int Simulation::listed_neighbours(std::size_t k) const { return impl_->stage.neighbours().count[k]; }
double Simulation::stage_acceleration(std::size_t k) const { return impl_->rates.acceleration(k).norm(); }

void Simulation::set_clock(double time, std::int64_t step, double last_dt) {
  time_ = time;
  step_ = step;
  last_dt_ = last_dt;
}

namespace {

/// The fastest owned particle relative to `frame`, over every rank if `comm`.
double fastest_relative(const ParticleStore& s, const Vec2& frame, const parallel::Communicator* comm) {
  double v2 = 0;
  const std::size_t n = s.n_owned;
  const double fx = frame.x(), fy = frame.y();
#pragma omp parallel for reduction(max : v2) schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const double ux = s.vx[k] - fx, uy = s.vy[k] - fy;
    v2 = std::max(v2, ux * ux + uy * uy);
  }
  const double v = std::sqrt(v2);
  return comm ? comm->max(v) : v;
}

/// The frame of lists about to be built (neighbour_schedule.hpp): the middle of the velocity
/// range along the image planes, or the rest frame where that frame has the faster particle;
/// `vrel` = the fastest particle relative to it. The same on every rank.
Vec2 lists_frame(const ParticleStore& s, const NeighbourSchedule& schedule, const parallel::Communicator* comm,
                 double& vrel) {
  double lx = HUGE_VAL, ly = HUGE_VAL, hx = -HUGE_VAL, hy = -HUGE_VAL;
  const std::size_t n = s.n_owned;
#pragma omp parallel for reduction(min : lx, ly) reduction(max : hx, hy) schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    lx = std::min(lx, s.vx[k]), hx = std::max(hx, s.vx[k]);
    ly = std::min(ly, s.vy[k]), hy = std::max(hy, s.vy[k]);
  }
  if (comm) lx = comm->min(lx), ly = comm->min(ly), hx = comm->max(hx), hy = comm->max(hy);
  const double vmax = fastest_relative(s, Vec2::Zero(), comm);
  if (!(lx <= hx && ly <= hy)) {  // no particles anywhere
    vrel = vmax;
    return Vec2::Zero();
  }
  const Vec2 u = schedule.frame_velocity(Vec2(lx, ly), Vec2(hx, hy));
  vrel = fastest_relative(s, u, comm);
  if (vrel < vmax) return u;
  vrel = vmax;
  return Vec2::Zero();
}

}  // namespace

// The second half of the health check: an instability that conserves energy. Every state a
// body can reach from its reference state (ρ0, e = 0) has e ≥ 0 — compression, tension,
// shear, plastic work and failure all store or dissipate energy — so the particles' internal
// energy Σ m e cannot fall below zero; what the energy-exact step (method.md §8) then
// conserves is the total, and a time step beyond the stability limit moves energy from
// internal into kinetic: a 10 m/s B4C impact at 20× the CFL bound reached Σ m e = −880 times
// the initial kinetic energy in its first step, and particles at 74× the impact speed,
// without a NaN. Round-off and discretisation leave Σ m e within a tiny fraction of the
// kinetic energy of zero, so the threshold −1 % of the kinetic energy is far from both. Over
// this rank's owned particles (`internal` = Σ m e and `kinetic` = Σ ½ m v², summed by the
// health check's pass); the diagnosis names the particle with the lowest e. Off for a
// state set by hand (particles_mutable()), which may start with elastic energy e does not hold.
parallel::Agreed Simulation::negative_internal_energy(const ParticleStore& s, double internal,
                                                     double kinetic, std::int64_t step,
                                                     double time) const {
  if (!(internal < -0.01 * kinetic)) return {};
  std::size_t low = 0;
  for (std::size_t k = 1; k < s.n_owned; ++k)
    if (s.e[k] < s.e[low]) low = k;
  const std::string& body = bodies_[static_cast<std::size_t>(s.body[low])].name;
  std::ostringstream msg;
  msg << "numerical failure: the particles' internal energy is negative, " << internal / kinetic
      << " times their kinetic energy (energy moved from internal to kinetic, as a time step "
         "beyond the stability limit does); lowest: particle "
      << s.id[low] << " of body " << body << ": energy = " << s.e[low] << " J/kg at step " << step
      << ", t = " << time << " s";
  return {true, s.id[low], msg.str(), body, "energy", s.e[low]};
}

void Simulation::advance(double max_dt) {
  Impl& im = *impl_;
  ParticleStore& s = store_;
  ParticleStore& n = im.start;
  distribute();
  parallel::Domain* dom = im.domain.get();  // null on one rank
  PhaseClock clock;  // step_profile.hpp
  // Neighbour lists with a skin (neighbour_schedule.hpp): rebuilt when a particle may have
  // moved by half the skin, including the motion to this step's half state (Δt never
  // exceeds the CFL bound of the state at tⁿ, so the lists serve both stages).
  // Displacements count in the lists' frame, so a translating body uses up no skin.
  const double vrel = fastest_relative(s, im.schedule.frame(), dom ? &comm_ : nullptr);
  const double dt_bound = std::fmin(next_dt(), max_dt);
  clock.lap(profile_.other);
  // Ranks rebuild together (one rank's motion decides for all: the serial decision).
  const bool due = im.schedule.due(s, time_, dt_bound, vrel);
  if (dom ? comm_.any(due) : due) {
    double frame_vrel = 0;
    const Vec2 frame = lists_frame(s, im.schedule, dom ? &comm_ : nullptr, frame_vrel);
    const double skin = im.schedule.skin_for(dt_bound, frame_vrel);
    const double cutoff = im.kernel.support() * (1.0 + 1e-9) + skin;
    if (dom) {  // new parts, migration and halo at the lists' range (parallel/domain.hpp)
      // Each particle's cost from the lists being replaced (none before the first build,
      // which every rank makes at the same step, so all ranks pass costs or none).
      const std::vector<std::int32_t>& listed = im.stage.neighbours().count;
      std::vector<std::int64_t> costs(s.n_owned);
      for (std::size_t k = 0; k < s.n_owned; ++k) costs[k] = parallel::particle_cost(k < listed.size() ? listed[k] : 0);
      // The halo also holds the nonlocal average's neighbours (within ℓ + skin).
      const double range = im.nonlocal.active() ? std::max(cutoff, im.nonlocal.reach() + skin) : cutoff;
      dom->rebalance(s, range, im.schedule.builds() > 0 ? &costs : nullptr);
    }
    im.stage.rebuild(s, time_, cutoff);
    im.nonlocal.rebuild(s, skin);
    im.schedule.built(s, time_, skin, frame);
  }
  const std::size_t no = s.n_owned;
  clock.lap(profile_.neighbours);
  // Halo rows: the owners' state before each pass, their gradients between the passes.
  HaloGradients halo_gradients;
  if (dom) halo_gradients = [dom](PairInputs& t) { dom->refresh_gradients(t); };
  auto refresh_halo = [&] {
    if (dom) dom->refresh_state(s);
  };

  // Stage 1: rates at tⁿ.
  refresh_halo();
  // The nonlocal damage drivers of the committed state, averaged once for both stages.
  if (im.nonlocal.active()) im.nonlocal.average(s, im.q_bar);
  im.stage.evaluate(s, time_, im.rates, halo_gradients, &profile_);
  clock = PhaseClock();

  // This rank's vote (its particle is an owned row here); the step is the ranks' minimum.
  last_vote_ = stable_time_step(s, im.rates, im.h, case_.numerics.cfl);
  const double local_stable = last_vote_.dt;
  const double stable = dom ? comm_.min(local_stable) : local_stable;
  // A collapse is judged on the stable step, not on a caller's cap (landing on a frame time
  // may legitimately ask for a tiny last step).
  if (!(stable > 1e-6 * dt0_)) {
    const double dt = stable;
    const std::size_t limiting = last_vote_.particle;
    // The limiting particle is the first (lowest id) attaining the step, on whichever rank.
    parallel::Agreed why;
    why.raised = no > 0 && local_stable == stable;
    if (why.raised) {
      std::ostringstream msg;
      msg << "time step collapsed to " << dt << " s (initial " << dt0_ << " s) at particle "
          << s.id[limiting] << " of body " << bodies_[static_cast<std::size_t>(s.body[limiting])].name
          << " at step " << step_ << ", t = " << time_ << " s";
      why.key = s.id[limiting];
      why.text = msg.str();
      why.body = bodies_[static_cast<std::size_t>(s.body[limiting])].name;
    }
    if (dom) why = dom->agree(why);
    throw NumericalFailure(why.text, why.key, why.body, "dt", dt, step_, time_);
  }
  const double dt = std::fmin(stable, max_dt);

  // Committed state at tⁿ (owned particles).
  n.copy_owned_from(s);

  // The constitutive update of every rank, with a failure on any rank raised on all of them
  // (before the next exchange, so no rank waits for one that gave up).
  auto update = [&](double span) {
    parallel::Agreed failed;
    try {
      advance_state(s, n, im.rates, span, materials_, case_.numerics.jh2_update,
                    im.nonlocal.active() ? &im.q_bar : nullptr);
    } catch (const std::exception& ex) {
      failed = {true, comm_.rank(), ex.what(), "", "", 0.0};
    }
    if (dom) failed = dom->agree(failed);
    if (failed.raised) throw std::runtime_error(failed.text);
  };
  try {
    // Predictor: half state at tⁿ + Δt/2.
    const double half = 0.5 * dt;
    clock.lap(profile_.other);
    update(half);
    clock.lap(profile_.materials);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < no; ++k) {
      s.x[k] = n.x[k] + half * n.vx[k];
      s.y[k] = n.y[k] + half * n.vy[k];
    }
    clock.lap(profile_.other);
    // Stage 2: rates at the half state, same neighbour lists and images.
    refresh_halo();
    im.stage.evaluate(s, time_ + half, im.rates, halo_gradients, &profile_);
    clock = PhaseClock();

    // Corrector: tⁿ⁺¹ from tⁿ with the half-state rates.
    update(dt);
    clock.lap(profile_.materials);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < no; ++k) {
      s.x[k] = n.x[k] + 0.5 * dt * (n.vx[k] + s.vx[k]);
      s.y[k] = n.y[k] + 0.5 * dt * (n.vy[k] + s.vy[k]);
    }
  } catch (const std::exception& ex) {
    s = n;  // keep the last good state
    throw NumericalFailure(std::string("constitutive update failed at step ") +
                               std::to_string(step_) + ": " + ex.what(),
                           -1, "", "material", 0.0, step_, time_);
  }
  im.stage.images().reflect_axis(s, 0.1 * im.h);
  // Inter-body non-penetration on the new state (contact_gap.hpp); the step's neighbour
  // lists hold every pair within 2h, far beyond the constraint distance.
  if (bodies_.size() > 1 && !dom) contact_impulses_ += enforce_contact_gap(s, im.stage.neighbours(), im.gap);
  if (bodies_.size() > 1 && dom && im.gap.fraction > 0.0) {
    refresh_halo();  // the partners' new positions and velocities
    contact_impulses_ += parallel::enforce_contact_gap_ranks(comm_, s, im.stage.neighbours(), im.gap,
                                                             &dom->contact_traffic());
  }
  // The same constraint against the rigid walls (per particle: any split agrees).
  contact_impulses_ += enforce_wall_gap(s, case_.walls, time_ + dt, im.gap);

  // Health check (exit 3 with a diagnosis, last good state kept): find the first bad
  // particle in parallel, then describe it.
  auto bad_field = [&](std::size_t k, double& value) -> const char* {
    const std::pair<const char*, double> fields[] = {
        {"x", s.x[k]},           {"y", s.y[k]},         {"vx", s.vx[k]}, {"vy", s.vy[k]},
        {"density", s.rho[k]},   {"energy", s.e[k]},    {"pressure", s.P[k]},
        {"sxx", s.has_deviator ? s.sxx[k] : 0.0}, {"syy", s.has_deviator ? s.syy[k] : 0.0},
        {"sxy", s.has_deviator ? s.sxy[k] : 0.0}};
    for (const auto& [name, v] : fields)
      if (!std::isfinite(v)) {
        value = v;
        return name;
      }
    if (!(s.rho[k] > 0.0)) {
      value = s.rho[k];
      return "density";
    }
    // A particle that left every body's reach (outside the reach box, or behind a wall).
    return im.reach.violation(s.x[k], s.y[k], time_ + dt, value);
  };
  // The same pass sums the energies of the energy test below.
  std::size_t first_bad = no;
  double internal = 0, kinetic = 0;
#pragma omp parallel for reduction(min : first_bad) reduction(+ : internal, kinetic) schedule(static)
  for (std::size_t k = 0; k < no; ++k) {
    double v;
    if (bad_field(k, v)) first_bad = std::min(first_bad, k);
    internal += s.mass[k] * s.e[k];
    kinetic += 0.5 * s.mass[k] * (s.vx[k] * s.vx[k] + s.vy[k] * s.vy[k]);
  }
  // The first bad particle of the scene is the lowest id (owned rows are in id order).
  parallel::Agreed failure;
  if (first_bad < no) {
    const std::size_t k = first_bad;
    double value = 0;
    const char* bad = bad_field(k, value);
    const std::string body = bodies_[static_cast<std::size_t>(s.body[k])].name;
    const std::int32_t pid = s.id[k];
    std::ostringstream msg;
    const std::string why = im.reach.explain(s.x[k], s.y[k], time_ + dt);
    msg << "numerical failure: particle " << pid << " of body " << body << ": " << bad << " = "
        << value << (why.empty() ? "" : " (" + why + ")") << " at step " << step_ + 1
        << ", t = " << time_ + dt << " s";
    failure = {true, pid, msg.str(), body, bad, value};
  } else if (energy_test_) {
    failure = negative_internal_energy(s, internal, kinetic, step_ + 1, time_ + dt);
  }
  if (dom) failure = dom->agree(failure);
  if (failure.raised) {
    s = n;
    throw NumericalFailure(failure.text, failure.key, failure.body, failure.field, failure.value,
                           step_ + 1, time_ + dt);
  }
  clock.lap(profile_.other);
  time_ += dt;
  ++step_;
  last_dt_ = dt;
}

namespace {
GlobalSums sums_of(const ParticleStore& s, bool rz) {
  GlobalSums g;
  double failed_mass = 0;
  for (std::size_t k = 0; k < s.n_owned; ++k) {
    const double m = s.mass[k];
    g.mass += m;
    g.px += m * s.vx[k];
    if (!rz) g.py += m * s.vy[k];
    g.kinetic += 0.5 * m * (s.vx[k] * s.vx[k] + s.vy[k] * s.vy[k]);
    g.internal += m * s.e[k];
    if (s.has_damage) {
      g.max_D = std::fmax(g.max_D, s.D[k]);
      if (s.D[k] >= 0.99) failed_mass += m;
    }
  }
  g.total = g.kinetic + g.internal;
  g.failed_fraction = g.mass > 0 ? failed_mass / g.mass : 0.0;
  return g;
}

/// The average over the particles at rows `rows` of `s`, in that order.
ProbeSample sample_of(const ParticleStore& s, const std::vector<std::size_t>& rows) {
  ProbeSample p;
  if (rows.empty()) return p;
  for (std::size_t k : rows) {
    p.x += s.x[k];
    p.y += s.y[k];
    p.vx += s.vx[k];
    p.vy += s.vy[k];
    p.pressure += s.P[k];
    // Probe stresses are the full Cauchy components σ = −P I + S (tension positive).
    p.sxx -= s.P[k];
    p.syy -= s.P[k];
    if (s.has_deviator) {
      p.sxx += s.sxx[k];
      p.syy += s.syy[k];
      p.sxy += s.sxy[k];
    }
    if (s.has_damage) p.D += s.D[k];
  }
  const double inv = 1.0 / static_cast<double>(rows.size());
  p.x *= inv;
  p.y *= inv;
  p.vx *= inv;
  p.vy *= inv;
  p.pressure *= inv;
  p.sxx *= inv;
  p.syy *= inv;
  p.sxy *= inv;
  p.D *= inv;
  return p;
}

}  // namespace

// Decomposed runs gather the rows on rank 0 in id order, the serial store's order, and sum
// there: the serial sums bit for bit (parallel/gather.hpp).
GlobalSums Simulation::sums() const {
  const bool rz = case_.scene.geometry == Geometry::axisymmetric;
  if (!distributed()) return sums_of(store_, rz);
  std::vector<parallel::FieldMember> read{&ParticleStore::mass, &ParticleStore::vx, &ParticleStore::vy,
                                          &ParticleStore::e};
  if (store_.has_damage) read.push_back(&ParticleStore::D);
  const ParticleStore all = parallel::gather_fields_by_id(comm_, store_, read);
  return comm_.broadcast_value(comm_.is_root() ? sums_of(all, rz) : GlobalSums{}, 0);
}

ProbeSample Simulation::sample(const ProbeGauge& g) const {
  std::vector<std::size_t> rows;
  if (!distributed()) {
    // ids are store indices while the store is not reordered (scene_builder assigns id = index).
    for (std::int32_t id : g.ids) rows.push_back(static_cast<std::size_t>(id));
    return sample_of(store_, rows);
  }
  for (std::int32_t id : g.ids) {
    const std::size_t k = parallel::owned_row(store_, id);
    if (k < store_.n_owned) rows.push_back(k);
  }
  const ParticleStore all = parallel::gather_by_id(comm_, store_, &rows);
  rows.clear();
  if (comm_.is_root())
    for (std::int32_t id : g.ids) rows.push_back(parallel::owned_row(all, id));
  return comm_.broadcast_value(comm_.is_root() ? sample_of(all, rows) : ProbeSample{}, 0);
}

}  // namespace shard
