#pragma once
// A small SIMD wrapper: packs of W doubles with the operations the pair kernels use, so one
// kernel source (written for a number type R) runs on scalars (R = Pack<1>, the reference)
// and on SIMD lanes (R = Pack<kWidth>).
//
// Every operation has the same IEEE semantics in every backend, so a lane of a vector
// evaluation gives the same bits as the scalar evaluation of the same inputs. The project
// compiles with -ffp-contract=off: a * b + c is two roundings everywhere, and a fused
// multiply–add is only where a kernel writes fma(a, b, c) — one rounding on targets with FMA
// (kFused; every backend of such a build, the scalar one included), two without (the portable
// build), so both passes of one build agree bit for bit either way. min/max follow the x86 rule
// min(a, b) = a < b ? a : b in all backends, the scalar one included.
//
// Backends, chosen by the compiler's target: AVX-512F (W = 8), AVX2 (W = 4), SSE2 (W = 2,
// the portable x86-64 baseline), and a plain-array fallback for other targets (W = 2).
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__AVX512F__) || defined(__AVX2__) || defined(__SSE2__)
#include <immintrin.h>
#endif

/// The pair kernels are many small functions on packs; they must be inlined into the pass
/// loops (a call returning a pack-of-structs goes through memory).
#define SHARD_INLINE [[gnu::always_inline]] inline

namespace shard::simd {

template <int W>
struct Pack;
template <int W>
struct Mask;
template <int W>
struct Index;

// ---------------------------------------------------------------------------------------
// Plain doubles, with the same semantics, so a kernel template also instantiates on double
// (unit tests call the kernels with plain numbers).
SHARD_INLINE double select(bool m, double a, double b) { return m ? a : b; }
SHARD_INLINE double min(double a, double b) { return a < b ? a : b; }
SHARD_INLINE double max(double a, double b) { return a > b ? a : b; }
SHARD_INLINE double abs(double a) { return std::fabs(a); }
SHARD_INLINE double sqrt(double a) { return std::sqrt(a); }
#if defined(__FMA__)
inline constexpr bool kFused = true;
SHARD_INLINE double fma(double a, double b, double c) { return __builtin_fma(a, b, c); }
#else
inline constexpr bool kFused = false;
SHARD_INLINE double fma(double a, double b, double c) { return a * b + c; }
#endif
SHARD_INLINE double copysign(double mag, double sgn) { return std::copysign(mag, sgn); }
SHARD_INLINE double min_abs(double a, double b) { return std::fabs(a) < std::fabs(b) ? a : b; }

// ---------------------------------------------------------------------------------------
// W = 1: the scalar reference.
template <>
struct Mask<1> {
  bool m;
  Mask() = default;
  explicit Mask(bool b) : m(b) {}
  [[gnu::always_inline]] friend Mask operator&&(Mask a, Mask b) { return Mask(a.m && b.m); }
  [[gnu::always_inline]] friend Mask operator||(Mask a, Mask b) { return Mask(a.m || b.m); }
  [[gnu::always_inline]] friend Mask operator!(Mask a) { return Mask(!a.m); }
  [[gnu::always_inline]] bool any() const { return m; }
  [[gnu::always_inline]] int bits() const { return m ? 1 : 0; }
};

template <>
struct Index<1> {
  std::int32_t i;
  [[gnu::always_inline]] static Index load(const std::int32_t* p) { return Index{*p}; }
  [[gnu::always_inline]] std::int32_t first() const { return i; }
  /// Lanes hold first() + lane: the rows can be loaded instead of gathered.
  [[gnu::always_inline]] bool consecutive() const { return true; }
};

template <>
struct Pack<1> {
  static constexpr int width = 1;
  double v;
  Pack() = default;
  Pack(double x) : v(x) {}  // NOLINT: broadcast, as for the vector packs
  [[gnu::always_inline]] static Pack load(const double* p) { return Pack(*p); }
  [[gnu::always_inline]] static Pack gather(const double* base, Index<1> idx) { return Pack(base[idx.i]); }
  [[gnu::always_inline]] void store(double* p) const { *p = v; }
  [[gnu::always_inline]] double lane(int) const { return v; }
  [[gnu::always_inline]] friend Pack operator+(Pack a, Pack b) { return Pack(a.v + b.v); }
  [[gnu::always_inline]] friend Pack operator-(Pack a, Pack b) { return Pack(a.v - b.v); }
  [[gnu::always_inline]] friend Pack operator*(Pack a, Pack b) { return Pack(a.v * b.v); }
  [[gnu::always_inline]] friend Pack operator/(Pack a, Pack b) { return Pack(a.v / b.v); }
  [[gnu::always_inline]] friend Pack operator-(Pack a) { return Pack(-a.v); }
  Pack& operator+=(Pack b) { return *this = *this + b; }
  Pack& operator-=(Pack b) { return *this = *this - b; }
  [[gnu::always_inline]] friend Mask<1> operator<(Pack a, Pack b) { return Mask<1>(a.v < b.v); }
  [[gnu::always_inline]] friend Mask<1> operator>(Pack a, Pack b) { return Mask<1>(a.v > b.v); }
  [[gnu::always_inline]] friend Mask<1> operator<=(Pack a, Pack b) { return Mask<1>(a.v <= b.v); }
  [[gnu::always_inline]] friend Mask<1> operator>=(Pack a, Pack b) { return Mask<1>(a.v >= b.v); }
  [[gnu::always_inline]] friend Mask<1> operator==(Pack a, Pack b) { return Mask<1>(a.v == b.v); }
  [[gnu::always_inline]] friend Mask<1> operator!=(Pack a, Pack b) { return Mask<1>(a.v != b.v); }
};

SHARD_INLINE Pack<1> select(Mask<1> m, Pack<1> a, Pack<1> b) { return m.m ? a : b; }
SHARD_INLINE Pack<1> min(Pack<1> a, Pack<1> b) { return a.v < b.v ? a : b; }
SHARD_INLINE Pack<1> max(Pack<1> a, Pack<1> b) { return a.v > b.v ? a : b; }
SHARD_INLINE Pack<1> abs(Pack<1> a) { return Pack<1>(std::fabs(a.v)); }
SHARD_INLINE Pack<1> sqrt(Pack<1> a) { return Pack<1>(std::sqrt(a.v)); }
SHARD_INLINE Pack<1> fma(Pack<1> a, Pack<1> b, Pack<1> c) { return Pack<1>(fma(a.v, b.v, c.v)); }
SHARD_INLINE Pack<1> copysign(Pack<1> mag, Pack<1> sgn) { return Pack<1>(std::copysign(mag.v, sgn.v)); }

/// Transposed load: out[f] lane l = row[l][f] for f < 8 — eight consecutive doubles of each of
/// W rows (64-byte aligned), as eight packs. The pair passes read neighbour rows this way.
SHARD_INLINE void load_transposed(const double* const row[1], Pack<1> out[8]) {
  for (int f = 0; f < 8; ++f) out[f] = Pack<1>(row[0][f]);
}

// ---------------------------------------------------------------------------------------
#if defined(__AVX512F__)
inline constexpr int kWidth = 8;

template <>
struct Mask<8> {
  __mmask8 m;
  Mask() = default;
  explicit Mask(__mmask8 b) : m(b) {}
  [[gnu::always_inline]] friend Mask operator&&(Mask a, Mask b) { return Mask(static_cast<__mmask8>(a.m & b.m)); }
  [[gnu::always_inline]] friend Mask operator||(Mask a, Mask b) { return Mask(static_cast<__mmask8>(a.m | b.m)); }
  [[gnu::always_inline]] friend Mask operator!(Mask a) { return Mask(static_cast<__mmask8>(~a.m)); }
  [[gnu::always_inline]] bool any() const { return m != 0; }
  [[gnu::always_inline]] int bits() const { return m; }
};

template <>
struct Index<8> {
  __m256i i;
  [[gnu::always_inline]] static Index load(const std::int32_t* p) {
    return Index{_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p))};
  }
  [[gnu::always_inline]] std::int32_t first() const { return _mm_cvtsi128_si32(_mm256_castsi256_si128(i)); }
  [[gnu::always_inline]] bool consecutive() const {
    const __m256i want = _mm256_add_epi32(_mm256_set1_epi32(first()), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    return _mm256_movemask_epi8(_mm256_cmpeq_epi32(i, want)) == -1;
  }
};

template <>
struct Pack<8> {
  static constexpr int width = 8;
  __m512d v;
  Pack() = default;
  Pack(__m512d x) : v(x) {}  // NOLINT
  Pack(double x) : v(_mm512_set1_pd(x)) {}  // NOLINT
  [[gnu::always_inline]] static Pack load(const double* p) { return Pack(_mm512_loadu_pd(p)); }
  // The masked forms with a zero source: GCC 12 warns about the unmasked ones' undefined source.
  [[gnu::always_inline]] static Pack gather(const double* base, Index<8> idx) {
    return Pack(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, idx.i, base, 8));
  }
  [[gnu::always_inline]] void store(double* p) const { _mm512_storeu_pd(p, v); }
  [[gnu::always_inline]] double lane(int k) const {
    alignas(64) double t[8];
    _mm512_store_pd(t, v);
    return t[k];
  }
  [[gnu::always_inline]] friend Pack operator+(Pack a, Pack b) { return Pack(_mm512_add_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator-(Pack a, Pack b) { return Pack(_mm512_sub_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator*(Pack a, Pack b) { return Pack(_mm512_mul_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator/(Pack a, Pack b) { return Pack(_mm512_div_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator-(Pack a) {
    return Pack(_mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(a.v), _mm512_set1_epi64(INT64_MIN))));
  }
  Pack& operator+=(Pack b) { return *this = *this + b; }
  Pack& operator-=(Pack b) { return *this = *this - b; }
  [[gnu::always_inline]] friend Mask<8> operator<(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)); }
  [[gnu::always_inline]] friend Mask<8> operator>(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)); }
  [[gnu::always_inline]] friend Mask<8> operator<=(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_LE_OQ)); }
  [[gnu::always_inline]] friend Mask<8> operator>=(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ)); }
  [[gnu::always_inline]] friend Mask<8> operator==(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_EQ_OQ)); }
  [[gnu::always_inline]] friend Mask<8> operator!=(Pack a, Pack b) { return Mask<8>(_mm512_cmp_pd_mask(a.v, b.v, _CMP_NEQ_UQ)); }
};

SHARD_INLINE Pack<8> select(Mask<8> m, Pack<8> a, Pack<8> b) { return Pack<8>(_mm512_mask_blend_pd(m.m, b.v, a.v)); }
SHARD_INLINE Pack<8> min(Pack<8> a, Pack<8> b) { return select(a < b, a, b); }
SHARD_INLINE Pack<8> max(Pack<8> a, Pack<8> b) { return select(a > b, a, b); }
SHARD_INLINE Pack<8> abs(Pack<8> a) {
  return Pack<8>(_mm512_castsi512_pd(_mm512_and_si512(_mm512_castpd_si512(a.v), _mm512_set1_epi64(INT64_MAX))));
}
SHARD_INLINE Pack<8> sqrt(Pack<8> a) { return Pack<8>(_mm512_maskz_sqrt_pd(0xFF, a.v)); }
SHARD_INLINE Pack<8> fma(Pack<8> a, Pack<8> b, Pack<8> c) { return Pack<8>(_mm512_fmadd_pd(a.v, b.v, c.v)); }
// vrangepd's min-abs (imm 2: |a| <= |b| ? a : b, the chosen value's sign) is one instruction
// for the compare and blend; it returns a where |a| = |b|, the generic min_abs below b: the
// same value unless a = −b, which the minmod limiter sends to zero.
#if defined(__AVX512DQ__)
SHARD_INLINE Pack<8> min_abs(Pack<8> a, Pack<8> b) { return Pack<8>(_mm512_range_pd(a.v, b.v, 2)); }
#endif
SHARD_INLINE Pack<8> copysign(Pack<8> mag, Pack<8> sgn) {
  const __m512i s = _mm512_set1_epi64(INT64_MIN);
  const __m512i m = _mm512_set1_epi64(INT64_MAX);
  return Pack<8>(_mm512_castsi512_pd(_mm512_or_si512(_mm512_and_si512(m, _mm512_castpd_si512(mag.v)),
                                                     _mm512_and_si512(s, _mm512_castpd_si512(sgn.v)))));
}

/// 8×8 transpose in registers: unpack pairs, then 128-bit and 256-bit lane shuffles.
SHARD_INLINE void load_transposed(const double* const row[8], Pack<8> out[8]) {
  __m512d r[8];
  for (int l = 0; l < 8; ++l) r[l] = _mm512_load_pd(row[l]);
  const __m512d t0 = _mm512_unpacklo_pd(r[0], r[1]), t1 = _mm512_unpackhi_pd(r[0], r[1]);
  const __m512d t2 = _mm512_unpacklo_pd(r[2], r[3]), t3 = _mm512_unpackhi_pd(r[2], r[3]);
  const __m512d t4 = _mm512_unpacklo_pd(r[4], r[5]), t5 = _mm512_unpackhi_pd(r[4], r[5]);
  const __m512d t6 = _mm512_unpacklo_pd(r[6], r[7]), t7 = _mm512_unpackhi_pd(r[6], r[7]);
  const __m512d u0 = _mm512_shuffle_f64x2(t0, t2, 0x88), u1 = _mm512_shuffle_f64x2(t1, t3, 0x88);
  const __m512d u2 = _mm512_shuffle_f64x2(t0, t2, 0xdd), u3 = _mm512_shuffle_f64x2(t1, t3, 0xdd);
  const __m512d u4 = _mm512_shuffle_f64x2(t4, t6, 0x88), u5 = _mm512_shuffle_f64x2(t5, t7, 0x88);
  const __m512d u6 = _mm512_shuffle_f64x2(t4, t6, 0xdd), u7 = _mm512_shuffle_f64x2(t5, t7, 0xdd);
  out[0] = Pack<8>(_mm512_shuffle_f64x2(u0, u4, 0x88));
  out[1] = Pack<8>(_mm512_shuffle_f64x2(u1, u5, 0x88));
  out[2] = Pack<8>(_mm512_shuffle_f64x2(u2, u6, 0x88));
  out[3] = Pack<8>(_mm512_shuffle_f64x2(u3, u7, 0x88));
  out[4] = Pack<8>(_mm512_shuffle_f64x2(u0, u4, 0xdd));
  out[5] = Pack<8>(_mm512_shuffle_f64x2(u1, u5, 0xdd));
  out[6] = Pack<8>(_mm512_shuffle_f64x2(u2, u6, 0xdd));
  out[7] = Pack<8>(_mm512_shuffle_f64x2(u3, u7, 0xdd));
}

// ---------------------------------------------------------------------------------------
#elif defined(__AVX2__)
inline constexpr int kWidth = 4;

template <>
struct Mask<4> {
  __m256d m;  // all-ones or all-zeros lanes
  Mask() = default;
  explicit Mask(__m256d b) : m(b) {}
  [[gnu::always_inline]] friend Mask operator&&(Mask a, Mask b) { return Mask(_mm256_and_pd(a.m, b.m)); }
  [[gnu::always_inline]] friend Mask operator||(Mask a, Mask b) { return Mask(_mm256_or_pd(a.m, b.m)); }
  [[gnu::always_inline]] friend Mask operator!(Mask a) {
    return Mask(_mm256_xor_pd(a.m, _mm256_castsi256_pd(_mm256_set1_epi64x(-1))));
  }
  [[gnu::always_inline]] bool any() const { return _mm256_movemask_pd(m) != 0; }
  [[gnu::always_inline]] int bits() const { return _mm256_movemask_pd(m); }
};

template <>
struct Index<4> {
  __m128i i;
  [[gnu::always_inline]] static Index load(const std::int32_t* p) { return Index{_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))}; }
  [[gnu::always_inline]] std::int32_t first() const { return _mm_cvtsi128_si32(i); }
  [[gnu::always_inline]] bool consecutive() const {
    const __m128i want = _mm_add_epi32(_mm_set1_epi32(first()), _mm_setr_epi32(0, 1, 2, 3));
    return _mm_movemask_epi8(_mm_cmpeq_epi32(i, want)) == 0xFFFF;
  }
};

template <>
struct Pack<4> {
  static constexpr int width = 4;
  __m256d v;
  Pack() = default;
  Pack(__m256d x) : v(x) {}  // NOLINT
  Pack(double x) : v(_mm256_set1_pd(x)) {}  // NOLINT
  [[gnu::always_inline]] static Pack load(const double* p) { return Pack(_mm256_loadu_pd(p)); }
  [[gnu::always_inline]] static Pack gather(const double* base, Index<4> idx) { return Pack(_mm256_i32gather_pd(base, idx.i, 8)); }
  [[gnu::always_inline]] void store(double* p) const { _mm256_storeu_pd(p, v); }
  [[gnu::always_inline]] double lane(int k) const {
    alignas(32) double t[4];
    _mm256_store_pd(t, v);
    return t[k];
  }
  [[gnu::always_inline]] friend Pack operator+(Pack a, Pack b) { return Pack(_mm256_add_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator-(Pack a, Pack b) { return Pack(_mm256_sub_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator*(Pack a, Pack b) { return Pack(_mm256_mul_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator/(Pack a, Pack b) { return Pack(_mm256_div_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator-(Pack a) { return Pack(_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))); }
  Pack& operator+=(Pack b) { return *this = *this + b; }
  Pack& operator-=(Pack b) { return *this = *this - b; }
  [[gnu::always_inline]] friend Mask<4> operator<(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)); }
  [[gnu::always_inline]] friend Mask<4> operator>(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)); }
  [[gnu::always_inline]] friend Mask<4> operator<=(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)); }
  [[gnu::always_inline]] friend Mask<4> operator>=(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)); }
  [[gnu::always_inline]] friend Mask<4> operator==(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)); }
  [[gnu::always_inline]] friend Mask<4> operator!=(Pack a, Pack b) { return Mask<4>(_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)); }
};

SHARD_INLINE Pack<4> select(Mask<4> m, Pack<4> a, Pack<4> b) { return Pack<4>(_mm256_blendv_pd(b.v, a.v, m.m)); }
SHARD_INLINE Pack<4> min(Pack<4> a, Pack<4> b) { return select(a < b, a, b); }
SHARD_INLINE Pack<4> max(Pack<4> a, Pack<4> b) { return select(a > b, a, b); }
SHARD_INLINE Pack<4> abs(Pack<4> a) { return Pack<4>(_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)); }
SHARD_INLINE Pack<4> sqrt(Pack<4> a) { return Pack<4>(_mm256_sqrt_pd(a.v)); }
#if defined(__FMA__)
SHARD_INLINE Pack<4> fma(Pack<4> a, Pack<4> b, Pack<4> c) { return Pack<4>(_mm256_fmadd_pd(a.v, b.v, c.v)); }
#else
SHARD_INLINE Pack<4> fma(Pack<4> a, Pack<4> b, Pack<4> c) { return a * b + c; }
#endif
SHARD_INLINE Pack<4> copysign(Pack<4> mag, Pack<4> sgn) {
  const __m256d s = _mm256_set1_pd(-0.0);
  return Pack<4>(_mm256_or_pd(_mm256_andnot_pd(s, mag.v), _mm256_and_pd(s, sgn.v)));
}

/// Two 4×4 transposes (the two halves of the eight doubles).
SHARD_INLINE void load_transposed(const double* const row[4], Pack<4> out[8]) {
  for (int h = 0; h < 2; ++h) {
    const __m256d r0 = _mm256_load_pd(row[0] + 4 * h), r1 = _mm256_load_pd(row[1] + 4 * h);
    const __m256d r2 = _mm256_load_pd(row[2] + 4 * h), r3 = _mm256_load_pd(row[3] + 4 * h);
    const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
    const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
    out[4 * h + 0] = Pack<4>(_mm256_permute2f128_pd(t0, t2, 0x20));
    out[4 * h + 1] = Pack<4>(_mm256_permute2f128_pd(t1, t3, 0x20));
    out[4 * h + 2] = Pack<4>(_mm256_permute2f128_pd(t0, t2, 0x31));
    out[4 * h + 3] = Pack<4>(_mm256_permute2f128_pd(t1, t3, 0x31));
  }
}

// ---------------------------------------------------------------------------------------
#elif defined(__SSE2__)
inline constexpr int kWidth = 2;

template <>
struct Mask<2> {
  __m128d m;
  Mask() = default;
  explicit Mask(__m128d b) : m(b) {}
  [[gnu::always_inline]] friend Mask operator&&(Mask a, Mask b) { return Mask(_mm_and_pd(a.m, b.m)); }
  [[gnu::always_inline]] friend Mask operator||(Mask a, Mask b) { return Mask(_mm_or_pd(a.m, b.m)); }
  [[gnu::always_inline]] friend Mask operator!(Mask a) { return Mask(_mm_xor_pd(a.m, _mm_castsi128_pd(_mm_set1_epi32(-1)))); }
  [[gnu::always_inline]] bool any() const { return _mm_movemask_pd(m) != 0; }
  [[gnu::always_inline]] int bits() const { return _mm_movemask_pd(m); }
};

template <>
struct Index<2> {
  std::int32_t i[2];
  [[gnu::always_inline]] static Index load(const std::int32_t* p) { return Index{{p[0], p[1]}}; }
  [[gnu::always_inline]] std::int32_t first() const { return i[0]; }
  [[gnu::always_inline]] bool consecutive() const { return i[1] == i[0] + 1; }
};

template <>
struct Pack<2> {
  static constexpr int width = 2;
  __m128d v;
  Pack() = default;
  Pack(__m128d x) : v(x) {}  // NOLINT
  Pack(double x) : v(_mm_set1_pd(x)) {}  // NOLINT
  [[gnu::always_inline]] static Pack load(const double* p) { return Pack(_mm_loadu_pd(p)); }
  [[gnu::always_inline]] static Pack gather(const double* base, Index<2> idx) { return Pack(_mm_set_pd(base[idx.i[1]], base[idx.i[0]])); }
  [[gnu::always_inline]] void store(double* p) const { _mm_storeu_pd(p, v); }
  [[gnu::always_inline]] double lane(int k) const {
    alignas(16) double t[2];
    _mm_store_pd(t, v);
    return t[k];
  }
  [[gnu::always_inline]] friend Pack operator+(Pack a, Pack b) { return Pack(_mm_add_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator-(Pack a, Pack b) { return Pack(_mm_sub_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator*(Pack a, Pack b) { return Pack(_mm_mul_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator/(Pack a, Pack b) { return Pack(_mm_div_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Pack operator-(Pack a) { return Pack(_mm_xor_pd(a.v, _mm_set1_pd(-0.0))); }
  Pack& operator+=(Pack b) { return *this = *this + b; }
  Pack& operator-=(Pack b) { return *this = *this - b; }
  [[gnu::always_inline]] friend Mask<2> operator<(Pack a, Pack b) { return Mask<2>(_mm_cmplt_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Mask<2> operator>(Pack a, Pack b) { return Mask<2>(_mm_cmpgt_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Mask<2> operator<=(Pack a, Pack b) { return Mask<2>(_mm_cmple_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Mask<2> operator>=(Pack a, Pack b) { return Mask<2>(_mm_cmpge_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Mask<2> operator==(Pack a, Pack b) { return Mask<2>(_mm_cmpeq_pd(a.v, b.v)); }
  [[gnu::always_inline]] friend Mask<2> operator!=(Pack a, Pack b) { return Mask<2>(_mm_cmpneq_pd(a.v, b.v)); }
};

SHARD_INLINE Pack<2> select(Mask<2> m, Pack<2> a, Pack<2> b) {
  return Pack<2>(_mm_or_pd(_mm_and_pd(m.m, a.v), _mm_andnot_pd(m.m, b.v)));
}
SHARD_INLINE Pack<2> min(Pack<2> a, Pack<2> b) { return select(a < b, a, b); }
SHARD_INLINE Pack<2> max(Pack<2> a, Pack<2> b) { return select(a > b, a, b); }
SHARD_INLINE Pack<2> abs(Pack<2> a) { return Pack<2>(_mm_andnot_pd(_mm_set1_pd(-0.0), a.v)); }
SHARD_INLINE Pack<2> sqrt(Pack<2> a) { return Pack<2>(_mm_sqrt_pd(a.v)); }
#if defined(__FMA__)
SHARD_INLINE Pack<2> fma(Pack<2> a, Pack<2> b, Pack<2> c) { return Pack<2>(_mm_fmadd_pd(a.v, b.v, c.v)); }
#else
SHARD_INLINE Pack<2> fma(Pack<2> a, Pack<2> b, Pack<2> c) { return a * b + c; }
#endif
SHARD_INLINE Pack<2> copysign(Pack<2> mag, Pack<2> sgn) {
  const __m128d s = _mm_set1_pd(-0.0);
  return Pack<2>(_mm_or_pd(_mm_andnot_pd(s, mag.v), _mm_and_pd(s, sgn.v)));
}

/// Four 2×2 transposes.
SHARD_INLINE void load_transposed(const double* const row[2], Pack<2> out[8]) {
  for (int q = 0; q < 4; ++q) {
    const __m128d r0 = _mm_load_pd(row[0] + 2 * q), r1 = _mm_load_pd(row[1] + 2 * q);
    out[2 * q + 0] = Pack<2>(_mm_unpacklo_pd(r0, r1));
    out[2 * q + 1] = Pack<2>(_mm_unpackhi_pd(r0, r1));
  }
}

// ---------------------------------------------------------------------------------------
#else
// Plain arrays for targets without x86 SIMD: the same semantics, lane by lane.
inline constexpr int kWidth = 2;

template <>
struct Mask<2> {
  bool m[2];
  [[gnu::always_inline]] friend Mask operator&&(Mask a, Mask b) { return Mask{{a.m[0] && b.m[0], a.m[1] && b.m[1]}}; }
  [[gnu::always_inline]] friend Mask operator||(Mask a, Mask b) { return Mask{{a.m[0] || b.m[0], a.m[1] || b.m[1]}}; }
  [[gnu::always_inline]] friend Mask operator!(Mask a) { return Mask{{!a.m[0], !a.m[1]}}; }
  bool any() const { return m[0] || m[1]; }
  int bits() const { return (m[0] ? 1 : 0) | (m[1] ? 2 : 0); }
};

template <>
struct Index<2> {
  std::int32_t i[2];
  [[gnu::always_inline]] static Index load(const std::int32_t* p) { return Index{{p[0], p[1]}}; }
  std::int32_t first() const { return i[0]; }
  bool consecutive() const { return i[1] == i[0] + 1; }
};

template <>
struct Pack<2> {
  static constexpr int width = 2;
  double v[2];
  Pack() = default;
  Pack(double x) : v{x, x} {}  // NOLINT
  Pack(double a, double b) : v{a, b} {}
  [[gnu::always_inline]] static Pack load(const double* p) { return Pack(p[0], p[1]); }
  [[gnu::always_inline]] static Pack gather(const double* base, Index<2> idx) { return Pack(base[idx.i[0]], base[idx.i[1]]); }
  [[gnu::always_inline]] void store(double* p) const { p[0] = v[0], p[1] = v[1]; }
  [[gnu::always_inline]] double lane(int k) const { return v[k]; }
#define SHARD_PACK2_OP(op) \
  [[gnu::always_inline]] friend Pack operator op(Pack a, Pack b) { return Pack(a.v[0] op b.v[0], a.v[1] op b.v[1]); }
  SHARD_PACK2_OP(+)
  SHARD_PACK2_OP(-)
  SHARD_PACK2_OP(*)
  SHARD_PACK2_OP(/)
#undef SHARD_PACK2_OP
  [[gnu::always_inline]] friend Pack operator-(Pack a) { return Pack(-a.v[0], -a.v[1]); }
  Pack& operator+=(Pack b) { return *this = *this + b; }
  Pack& operator-=(Pack b) { return *this = *this - b; }
#define SHARD_PACK2_CMP(op) \
  [[gnu::always_inline]] friend Mask<2> operator op(Pack a, Pack b) { return Mask<2>{{a.v[0] op b.v[0], a.v[1] op b.v[1]}}; }
  SHARD_PACK2_CMP(<)
  SHARD_PACK2_CMP(>)
  SHARD_PACK2_CMP(<=)
  SHARD_PACK2_CMP(>=)
  SHARD_PACK2_CMP(==)
  SHARD_PACK2_CMP(!=)
#undef SHARD_PACK2_CMP
};

SHARD_INLINE Pack<2> select(Mask<2> m, Pack<2> a, Pack<2> b) {
  return Pack<2>(m.m[0] ? a.v[0] : b.v[0], m.m[1] ? a.v[1] : b.v[1]);
}
SHARD_INLINE Pack<2> min(Pack<2> a, Pack<2> b) { return select(a < b, a, b); }
SHARD_INLINE Pack<2> max(Pack<2> a, Pack<2> b) { return select(a > b, a, b); }
SHARD_INLINE Pack<2> abs(Pack<2> a) { return Pack<2>(std::fabs(a.v[0]), std::fabs(a.v[1])); }
SHARD_INLINE Pack<2> sqrt(Pack<2> a) { return Pack<2>(std::sqrt(a.v[0]), std::sqrt(a.v[1])); }
SHARD_INLINE Pack<2> fma(Pack<2> a, Pack<2> b, Pack<2> c) { return Pack<2>(fma(a.v[0], b.v[0], c.v[0]), fma(a.v[1], b.v[1], c.v[1])); }
SHARD_INLINE Pack<2> copysign(Pack<2> m, Pack<2> s) {
  return Pack<2>(std::copysign(m.v[0], s.v[0]), std::copysign(m.v[1], s.v[1]));
}

inline void load_transposed(const double* const row[2], Pack<2> out[8]) {
  for (int f = 0; f < 8; ++f) out[f] = Pack<2>(row[0][f], row[1][f]);
}
#endif

/// The argument of smaller magnitude, b where |a| = |b| (the minmod limiter's use has a = b
/// there), for the scalar reference and the backends without an instruction for it.
template <int W>
SHARD_INLINE Pack<W> min_abs(Pack<W> a, Pack<W> b) {
  return select(abs(a) < abs(b), a, b);
}

/// Whether any lane of a mask is set (plain bools too, for kernels instantiated on double).
SHARD_INLINE bool any(bool m) { return m; }
template <int W>
SHARD_INLINE bool any(Mask<W> m) { return m.any(); }

/// The widest pack this build supports.
using Wide = Pack<kWidth>;

}  // namespace shard::simd
