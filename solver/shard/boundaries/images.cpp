#include "shard/boundaries/images.hpp"

#include <cmath>

namespace shard {

Images::Images(Geometry g, const std::vector<WallSpec>& walls) : geometry_(g) {
  if (g == Geometry::axisymmetric) {
    MirrorPlane axis;
    axis.normal = Vec2(0, 1);
    axis.point0 = Vec2::Zero();
    axis.velocity = Vec2::Zero();
    axis.slip = true;
    axis.tension = true;  // symmetry: the axis carries tension
    axis.axis = true;
    planes_.push_back(axis);
  }
  for (const WallSpec& w : walls) {
    MirrorPlane p;
    p.normal = w.normal.normalized();
    p.point0 = w.point;
    p.velocity = w.velocity;
    p.slip = w.slip;
    p.tension = w.tension;
    planes_.push_back(p);
  }
  const int P = static_cast<int>(planes_.size());
  codes_ = 1 + P + P * P;
}

namespace {

ImageTransform plane_transform(const MirrorPlane& p, double time) {
  ImageTransform t;
  const Vec2& n = p.normal;
  t.R = Mat2::Identity() - 2.0 * n * n.transpose();
  const Vec2 point = p.point0 + time * p.velocity;
  t.b = (Mat2::Identity() - t.R) * point;  // x_g = R (x − p) + p
  if (p.slip) {
    t.T = t.R;  // normal velocity reflected relative to the wall: v_g = R (v − v_w) + v_w
    t.c = (Mat2::Identity() - t.R) * p.velocity;
  } else {
    t.T = -Mat2::Identity();  // v_g = 2 v_w − v
    t.c = 2.0 * p.velocity;
  }
  t.rule = p.tension ? ContactRule::bonded
         : p.slip    ? ContactRule::sliding
                     : ContactRule::no_tension;
  return t;
}

ImageTransform compose(const ImageTransform& outer, const ImageTransform& inner) {
  ImageTransform t;
  t.R = outer.R * inner.R;
  t.b = outer.R * inner.b + outer.b;
  t.T = outer.T * inner.T;
  t.c = outer.T * inner.c + outer.c;
  t.rule = combine(outer.rule, inner.rule);
  return t;
}

bool parallel(const MirrorPlane& a, const MirrorPlane& b) {
  return std::fabs(std::fabs(a.normal.dot(b.normal)) - 1.0) < 1e-12;
}

}  // namespace

ImageTransform Images::transform(int code, double time) const {
  const int P = static_cast<int>(planes_.size());
  if (code <= 0) return ImageTransform{};
  if (code <= P) return plane_transform(planes_[static_cast<std::size_t>(code - 1)], time);
  const int q = (code - 1 - P) / P, p = (code - 1 - P) % P;
  return compose(plane_transform(planes_[static_cast<std::size_t>(p)], time),
                 plane_transform(planes_[static_cast<std::size_t>(q)], time));
}

void Images::select(const PairInputs& t, double time, double reach) {
  source_.clear();
  code_.clear();
  const int P = static_cast<int>(planes_.size());
  std::vector<Vec2>& pos = pos_;  // positions of the images made so far (corner candidates)
  pos.clear();
  for (int pl = 0; pl < P; ++pl) {
    const MirrorPlane& p = planes_[static_cast<std::size_t>(pl)];
    const ImageTransform tp = plane_transform(p, time);
    const Vec2 point = p.point0 + time * p.velocity;
    for (std::size_t k = 0; k < t.n_local; ++k) {
      const Vec2 x(t.x(k), t.y(k));
      const double dist = (x - point).dot(p.normal);
      if (dist < 0.0 || dist >= reach) continue;
      source_.push_back(static_cast<std::int32_t>(k));
      code_.push_back(1 + pl);
      pos.push_back(tp.R * x + tp.b);
    }
    // Corner images: images across an earlier plane not parallel to this one.
    const std::size_t made = source_.size();
    for (std::size_t g = 0; g < made; ++g) {
      const int q = code_[g] - 1;
      if (q < 0 || q >= P || q >= pl || parallel(planes_[static_cast<std::size_t>(q)], p)) continue;
      const double dist = (pos[g] - point).dot(p.normal);
      if (dist < 0.0 || dist >= reach) continue;
      source_.push_back(source_[g]);
      code_.push_back(1 + P + P * q + pl);
      pos.push_back(tp.R * pos[g] + tp.b);
    }
  }
}

void Images::fill(PairInputs& t, double time) const {
  const std::size_t nl = t.n_local;
  std::vector<ImageTransform> tr(static_cast<std::size_t>(codes_));
  for (int c = 1; c < codes_; ++c) tr[static_cast<std::size_t>(c)] = transform(c, time);
  const auto n = source_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t g = 0; g < n; ++g) {
    const std::size_t k = nl + g;
    const auto s = static_cast<std::size_t>(source_[g]);
    const ImageTransform& m = tr[static_cast<std::size_t>(code_[g])];
    const PairRow& src = t.rows[s];
    PairRow& img = t.rows[k];
    // p = R x_s (exact for axis-aligned planes), b the offset: x_g = p + b.
    const Vec2 p = m.R * Vec2(src.px, src.py);
    const Vec2 v = m.T * Vec2(src.vx, src.vy) + m.c;
    Mat2 S;
    S << src.sxx, src.sxy, src.sxy, src.syy;
    const Mat2 Sg = m.R * S * m.R.transpose();
    img.px = p.x();
    img.py = p.y();
    img.bx = m.b.x();
    img.by = m.b.y();
    img.vx = v.x();
    img.vy = v.y();
    img.sxx = Sg(0, 0);
    img.syy = Sg(1, 1);
    img.sxy = Sg(0, 1);
    img.Z = src.Z;
    img.Zs = src.Zs;
    img.c3 = src.c3;
    img.vol = src.vol;
    img.body = src.body;
    img.flags = row_flags(m.rule, row_failed(src.flags));
    img.key = src.key + static_cast<double>(code_[g]);
    t.source[k] = static_cast<std::int32_t>(s);
    t.transform[k] = code_[g];
  }
}

void Images::fill_gradients(PairInputs& t) const {
  using G = PairInputs;
  const std::size_t nl = t.n_local;
  std::vector<ImageTransform> tr(static_cast<std::size_t>(codes_));
  for (int c = 1; c < codes_; ++c) tr[static_cast<std::size_t>(c)] = transform(c, 0.0);  // R, T only
  const auto n = source_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t g = 0; g < n; ++g) {
    const std::size_t k = nl + g;
    const auto s = static_cast<std::size_t>(source_[g]);
    const ImageTransform& m = tr[static_cast<std::size_t>(code_[g])];
    const double* sg = t.rows[s].g;
    double* out = t.rows[k].g;
    Mat2 dv;
    dv << sg[G::vxx], sg[G::vxy], sg[G::vyx], sg[G::vyy];
    const Mat2 dvg = m.T * dv * m.R.transpose();
    out[G::vxx] = dvg(0, 0);
    out[G::vxy] = dvg(0, 1);
    out[G::vyx] = dvg(1, 0);
    out[G::vyy] = dvg(1, 1);
    // The foreign colour gradient is a vector: n_g = R n_s (and a body facing its images
    // across a free-slip plane sees the normals it would see facing its mirrored twin).
    const Vec2 cg = m.R * Vec2(sg[G::colour_x], sg[G::colour_y]);
    out[G::colour_x] = cg.x();
    out[G::colour_y] = cg.y();
    const Vec2 pg = m.R * Vec2(t.plane_colour[2 * s], t.plane_colour[2 * s + 1]);
    t.plane_colour[2 * k] = pg.x();
    t.plane_colour[2 * k + 1] = pg.y();
    constexpr auto S = static_cast<std::size_t>(PairInputs::kSlotDoubles);
    for (std::size_t q = 0; t.body_slots && q < S; q += 3) {  // per-body slots: the body, its colour mapped
      const Vec2 bc = m.R * Vec2(t.body_colour[S * s + q + 1], t.body_colour[S * s + q + 2]);
      t.body_colour[S * k + q] = t.body_colour[S * s + q];
      t.body_colour[S * k + q + 1] = bc.x();
      t.body_colour[S * k + q + 2] = bc.y();
    }
    // σ_g(x_g) = R σ(x_s) Rᵀ with x_s = Rᵀ (x_g − b): ∂σ_g/∂x_g,b = R (∂σ/∂x_s,c Rᵀ_cb) Rᵀ.
    Mat2 dS[2];
    for (int c = 0; c < 2; ++c) {
      const double sxx = sg[c == 0 ? G::sxx_x : G::sxx_y];
      const double syy = sg[c == 0 ? G::syy_x : G::syy_y];
      const double sxy = sg[c == 0 ? G::sxy_x : G::sxy_y];
      dS[c] << sxx, sxy, sxy, syy;
    }
    for (int b = 0; b < 2; ++b) {
      Mat2 mm = dS[0] * m.R(b, 0) + dS[1] * m.R(b, 1);  // Σ_c ∂σ/∂x_c (Rᵀ)_cb, (Rᵀ)_cb = R_bc
      mm = m.R * mm * m.R.transpose();
      out[b == 0 ? G::sxx_x : G::sxx_y] = mm(0, 0);
      out[b == 0 ? G::syy_x : G::syy_y] = mm(1, 1);
      out[b == 0 ? G::sxy_x : G::sxy_y] = mm(0, 1);
    }
  }
}

void Images::reflect_axis(ParticleStore& s, double y_min) const {
  if (geometry_ != Geometry::axisymmetric) return;
  for (std::size_t k = 0; k < s.n_owned; ++k) {
    if (s.y[k] < y_min) {
      s.y[k] = 2.0 * y_min - s.y[k];
      s.vy[k] = std::fabs(s.vy[k]);
    }
  }
}

}  // namespace shard
