// The per-triangle vector helpers of vtkTangentSpaceFilter: finiteness,
// normalisation that survives 1e-30 and 1e+30, a fast angle, Gram-Schmidt and
// the final tangent of a vertex (a private unit of the module; header-only,
// inlined where they are hot).
#ifndef PlanetTangentMath_h
#define PlanetTangentMath_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

// The per-triangle helpers are small and hot: make sure they are inlined.
#if defined(__GNUC__) || defined(__clang__)
#define PLANET_INLINE inline __attribute__((always_inline))
// For lambdas that take or return vectors: a call between code compiled for
// different vector widths (AVX2 and the baseline) would pass them in
// registers the other side does not read.
#define PLANET_INLINE_LAMBDA __attribute__((always_inline))
#else
#define PLANET_INLINE inline
#define PLANET_INLINE_LAMBDA
#endif

namespace planetshading
{
using glm::dvec2;
using glm::dvec3;

// A tangent that keeps less than this fraction of its length after removing
// its normal component (or after its contributions cancel) has no direction.
constexpr double kParallelRelative = 1e-6;

PLANET_INLINE bool IsFinite(const dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

PLANET_INLINE bool IsFinite(const dvec2& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y);
}

inline dvec3 SafeNormalizeScaled(const dvec3& v);

/// Unit vector, or zero when the input has no usable direction. Very small
/// and very large vectors are scaled by their largest component first, so
/// 1e-30 and 1e+30 inputs normalise exactly.
PLANET_INLINE dvec3 SafeNormalize(const dvec3& v)
{
  const double l2 = glm::dot(v, v);
  if (l2 > 1e-280 && l2 < 1e280)
  {
    return v * (1.0 / std::sqrt(l2));
  }
  return SafeNormalizeScaled(v);
}

/// Whether SafeNormalize(v) is nonzero, without its square root and division.
PLANET_INLINE bool HasDirection(const dvec3& v)
{
  const double l2 = glm::dot(v, v);
  return (l2 > 1e-280 && l2 < 1e280) || SafeNormalizeScaled(v) != dvec3(0.0);
}

inline dvec3 SafeNormalizeScaled(const dvec3& v)
{
  if (!IsFinite(v))
  {
    return dvec3(0.0);
  }
  const double m = std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) });
  if (!(m > 0.0))
  {
    return dvec3(0.0);
  }
  const dvec3 s = v / m;
  return s / std::sqrt(glm::dot(s, s));
}

/// atan(t) for t in [0, 1] to about 1e-7 rad: a minimax polynomial in t^2
/// (Abramowitz-Stegun style), evaluated by Estrin's scheme (pairs, then pairs
/// of pairs), which leaves the processor independent products instead of one
/// long chain of them.
template <typename T>
PLANET_INLINE T AtanUnit(T t)
{
  const T t2 = t * t;
  const T t4 = t2 * t2;
  const T t8 = t4 * t4;
  const T p01 = 0.99999932 + t2 * -0.33329856;
  const T p23 = 0.19946536 + t2 * -0.13908534;
  const T p45 = 0.09642004 + t2 * -0.05590988;
  const T p67 = 0.02186123 + t2 * -0.00405404;
  return t * ((p01 + t4 * p23) + t8 * (p45 + t4 * p67));
}

#if defined(__GNUC__) || defined(__clang__)
#define PLANET_HAS_PAIRS 1
/// Two and four doubles in one vector register: the frame builder computes
/// that many triangles at once (four where the processor has AVX2). Each lane
/// is IEEE arithmetic, the same as scalar code's.
typedef double Pair __attribute__((vector_size(16)));
typedef double Quad __attribute__((vector_size(32)));
/// What comparing two vectors gives: all bits set per true lane.
template <typename V>
using MaskOf = decltype(V{} < V{});
typedef MaskOf<Pair> PairMask;

template <typename V>
constexpr int LanesOf()
{
  return static_cast<int>(sizeof(V) / sizeof(double));
}

/// The vector whose lane j is f(j): built in registers (element-wise
/// assignment would go through memory, and the vector's load then waits for
/// the elements' stores).
template <typename V, typename F, std::size_t... J>
PLANET_INLINE V MakeLanesOf(F&& f, std::index_sequence<J...>)
{
  return V{ f(static_cast<int>(J))... };
}
template <typename V, typename F>
PLANET_INLINE V MakeLanes(F&& f)
{
  return MakeLanesOf<V>(f, std::make_index_sequence<LanesOf<V>()>());
}

/// x in every lane.
template <typename V>
PLANET_INLINE V Splat(double x)
{
  return V{} + x;
}

/// std::abs per lane (the sign bit cleared).
template <typename V>
PLANET_INLINE V Abs(V x)
{
  MaskOf<V> bits;
  std::memcpy(&bits, &x, sizeof x);
  bits &= 0x7fffffffffffffffLL;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

/// std::max and std::min per lane (the same operands returned for NaN).
template <typename V>
PLANET_INLINE V Max(const V& a, const V& b)
{
  return a < b ? b : a;
}
template <typename V>
PLANET_INLINE V Min(const V& a, const V& b)
{
  return b < a ? b : a;
}

/// Whether some lane of the mask is true.
template <typename M>
PLANET_INLINE bool AnyLane(const M& m)
{
  bool any = false;
  for (int j = 0; j < static_cast<int>(sizeof(M) / sizeof(m[0])); ++j)
  {
    any = any || m[j] != 0;
  }
  return any;
}

/// Bit j set where lane j of the mask is true.
template <typename M>
PLANET_INLINE unsigned LaneBits(const M& m)
{
  unsigned bits = 0;
  for (int j = 0; j < static_cast<int>(sizeof(M) / sizeof(m[0])); ++j)
  {
    bits |= unsigned(m[j] != 0) << j;
  }
  return bits;
}

template <typename V>
PLANET_INLINE V Sqrt(const V& x)
{
  V r;
  for (int j = 0; j < LanesOf<V>(); ++j)
  {
    r[j] = std::sqrt(x[j]);
  }
  return r;
}

/// atan2(y, x) per lane for y > 0 (angles in [0, pi]), to about 1e-7 rad;
/// lanes that are not `valid` compute atan(0) instead of dividing by what
/// may be zero.
template <typename V>
PLANET_INLINE V CornerAngles(const V& y, const V& x, const MaskOf<V>& valid)
{
  const V ax = Abs(x);
  const MaskOf<V> steep = y > ax;
  V a = AtanUnit((valid ? (steep ? ax : y) : Splat<V>(0.0)) /
                 (valid ? (steep ? y : ax) : Splat<V>(1.0)));
  a = steep ? 0.5 * M_PI - a : a;
  return x < 0.0 ? M_PI - a : a;
}

#endif

/// The angles atan2(y, x0) and atan2(y, x1) for y > 0 (angles in [0, pi]),
/// to about 1e-7 rad, instead of libm's atan2, which cost a fifth of the run
/// time: the two corner angles of a triangle share y (twice its area). Used
/// only for angle weights, where such an error is far below what changes a
/// tangent.
PLANET_INLINE void AnglesFromSinCos(double y, double x0, double x1, double angles[2])
{
#if defined(PLANET_HAS_PAIRS)
  const PairMask all = { -1, -1 };
  const Pair a = CornerAngles(Pair{ y, y }, Pair{ x0, x1 }, all);
  angles[0] = a[0];
  angles[1] = a[1];
#else
  const double xs[2] = { x0, x1 };
  for (int i = 0; i < 2; ++i)
  {
    const double ax = std::abs(xs[i]);
    const bool steep = y > ax;
    double a = AtanUnit(steep ? ax / y : y / ax);
    a = steep ? 0.5 * M_PI - a : a;
    angles[i] = xs[i] < 0.0 ? M_PI - a : a;
  }
#endif
}

/// x rounded to float, as a double. The rounding is kept from the
/// optimiser: GCC 12's SLP vectorizer folds a pair of doubles' conversion to
/// float and back into nothing (at -O2 and above).
PLANET_INLINE double RoundedToFloat(double x)
{
  float f = static_cast<float>(x);
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
  __asm__("" : "+x"(f)); // opaque: the value must be a float in a register here
#else
  volatile float kept = f;
  f = kept;
#endif
  return f;
}

/// Deterministic unit vector perpendicular to a unit n.
inline dvec3 PerpendicularTo(const dvec3& n)
{
  const dvec3 a = std::abs(n.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
  return SafeNormalize(a - glm::dot(n, a) * n);
}

/// Gram-Schmidt: the part of t perpendicular to the unit normal n, normalised;
/// zero when t is zero or (nearly) parallel to n.
inline dvec3 OrthogonalTangent(const dvec3& t, const dvec3& n)
{
  const dvec3 ut = SafeNormalize(t);
  const dvec3 p = ut - glm::dot(n, ut) * n;
  if (!(glm::dot(p, p) > kParallelRelative * kParallelRelative))
  {
    return dvec3(0.0);
  }
  return SafeNormalize(p);
}

/// The unit tangent from a vertex's sum t of contributions whose lengths add
/// up to tanLength, made perpendicular to the unit normal n; zero when the
/// contributions (nearly) cancel, as on a mirror line, or t is parallel to n.
/// Squared tests and one square root for ordinary magnitudes; the scaled
/// functions above for extreme ones.
PLANET_INLINE dvec3 FinalTangent(const dvec3& t, double tanLength, const dvec3& n)
{
  const double tt = glm::dot(t, t);
  constexpr double r2 = kParallelRelative * kParallelRelative;
  if (tt > 1e-280 && tanLength < 1e140) // tt <= tanLength^2: no overflow below
  {
    if (!(tt > r2 * (tanLength * tanLength)))
    {
      return dvec3(0.0);
    }
    const dvec3 p = t - glm::dot(n, t) * n;
    const double pp = glm::dot(p, p);
    return pp > r2 * tt ? p * (1.0 / std::sqrt(pp)) : dvec3(0.0);
  }
  const bool cancelled = !(std::sqrt(tt) > kParallelRelative * tanLength);
  return cancelled ? dvec3(0.0) : OrthogonalTangent(t, n);
}
} // namespace planetshading

#endif
