#pragma once
// Segment integration for the emission-absorption model of SPEC §4 (Max 1995).
//
// A ray segment of world length L crosses one cell; the scalar along it is linear from s0 at
// t = 0 (the end nearer the eye) to s1 at t = L. With the transfer function's c(s) and tau(s),
//   colour   C = integral_0^L c(t) tau(t) exp(-integral_0^t tau) dt     (premultiplied)
//   opacity  a = 1 - exp(-integral_0^L tau).
// integrate_segment() splits the segment at the control points it crosses and integrates each
// linear piece in closed form (see emission_weights), compositing the pieces front to back.
// A renderer composites segments back to front: C = C_seg + (1 - a_seg) C (see over()).
//
// Accuracy (measured by tests/render/integrator_*_test.cpp against a 50-digit quadrature, over
// piece optical depths 1e-300 .. 1e4, every regime and both sides of every seam): relative
// error per component at most 1.5e-14 (series regime ~1e-15, closed forms ~1e-15 for D >= 1,
// rising towards 1.5e-14 at the seam D = 0.25); no NaN or Inf for finite inputs. "Exact" below
// means exact for the model up to this rounding.
//
// Cost (bench/integrator_bench.cpp, one core of the 2.6 GHz build machine, shared): one piece
// 27 ns (D ~ 1e-3) to 45 ns (D ~ 0.1 .. 100); two pieces 70 .. 115 ns.
#include "render/transfer_function.h"

#include <string>
#include <string_view>

namespace vo {

// Premultiplied colour and opacity of a segment.
struct SegmentRGBA {
    double r = 0, g = 0, b = 0, a = 0;
};

// Front-to-back composition, premultiplied: `front` seen in front of `back`.
inline SegmentRGBA over(const SegmentRGBA& front, const SegmentRGBA& back) {
    const double t = 1.0 - front.a;
    return {front.r + t * back.r, front.g + t * back.g, front.b + t * back.b, front.a + t * back.a};
}

// ---- one linear piece -------------------------------------------------------------------
// On a piece of length l with extinction tau_f at the front and tau_b at the back (linear in
// between) and colour c_f, c_b (linear), the colour is C = front * c_f + back * c_b with
//   front = integral_0^1 (1 - u) tau(u) exp(-T(u)) du,  back = integral_0^1 u tau(u) exp(-T(u)) du
// in units where the piece has length 1: tau(u) = A (1 - u) + B u, A = l tau_f, B = l tau_b,
// T(u) = A u + (B - A) u^2 / 2. Both weights are >= 0 and front + back = opacity = 1 - exp(-D),
// D = (A + B) / 2 the piece's optical depth.
struct EmissionWeights {
    double front = 0, back = 0, opacity = 0;
};

// The regimes of emission_weights (their formulas are in integrator.cpp):
//  zero           D == 0                                   all zero, exactly
//  series         0 < D < 0.25                             power series in D and (B-A)/(A+B)
//  constant       D >= 0.25, B == A                        constant-extinction closed form
//  rising         D >= 0.25, B > A                         scaled erfc (erfcx) form
//  falling        D >= 0.25, B < A                         Dawson form
//  opaque         D > 1e300 (or infinite)                  front = opacity = 1, back = 0
enum class WeightRegime { zero, series, constant, rising, falling, opaque };
const char* to_string(WeightRegime r);
WeightRegime emission_regime(double depth_front, double depth_back);

// depth_front = A = l tau_f >= 0, depth_back = B = l tau_b >= 0. Exact for the model (see the
// accuracy note above).
EmissionWeights emission_weights(double depth_front, double depth_back);

// ---- whole segments ---------------------------------------------------------------------
// The exact integral of the segment (premultiplied RGB, opacity); length >= 0 and finite,
// s0, s1 finite (VO_CHECK). A zero length gives exactly zero; s0 == s1 uses the constant
// closed form C = c (1 - exp(-tau L)), a = -expm1(-tau L), with tau, c right-continuous.
SegmentRGBA integrate_segment(const TransferFunction& tf, double s0, double s1, double length);

// Approximate: tau and c at the midpoint scalar (s0 + s1) / 2, a = -expm1(-tau L), C = c a.
SegmentRGBA integrate_piecewise_constant(const TransferFunction& tf, double s0, double s1,
                                         double length);
// Approximate: `steps` equal sub-segments, each with tau and c at its midpoint scalar and the
// exact exponential of that constant (alpha_i = -expm1(-tau_i L / steps)), composited front to
// back (a midpoint Riemann sum of the optical depth). steps == 1 is the piecewise constant.
SegmentRGBA integrate_riemann(const TransferFunction& tf, double s0, double s1, double length,
                              int steps);

enum class IntegratorKind { exact, piecewise_constant, riemann };
const char* to_string(IntegratorKind k);

// One signature for all integrators, so that a renderer can take any of them.
struct Integrator {
    IntegratorKind kind = IntegratorKind::exact;
    int steps = 1; // riemann only: 1 .. kMaxSteps

    static constexpr int kMaxSteps = 1 << 20;

    SegmentRGBA operator()(const TransferFunction& tf, double s0, double s1, double length) const;
    void validate() const; // VO_CHECK: steps in range
    // "exact", "piecewise_constant" or "riemann:N"; parse() is the inverse and throws
    // InputError(source, "", what) on anything else.
    std::string name() const;
    static Integrator parse(std::string_view text, const std::string& source);
};

// ---- order-independent modes ------------------------------------------------------------
// X-ray: emission and absorption without attenuation. For a segment, the optical depth
// integral_0^L tau and the unattenuated emission integral_0^L c tau (per channel). Both are
// additive over segments, so a renderer may accumulate them in any order; an X-ray image is
// then (emission sum, 1 - exp(-depth sum)) or exp(-depth sum) as a transmission image. Exact
// (closed form per piece with non-negative terms: l (c_f t_f / 3 + (c_f t_b + c_b t_f) / 6 +
// c_b t_b / 3)).
struct XraySegment {
    double r = 0, g = 0, b = 0; // integral of c tau
    double depth = 0;           // integral of tau
};
XraySegment xray_segment(const TransferFunction& tf, double s0, double s1, double length);

// Maximum intensity projection: the scalar is linear along a segment, so its maximum is at an
// end. Exact. A renderer keeps the largest value per pixel and maps it through the transfer
// function's colour at the end.
inline double max_scalar_on_segment(double s0, double s1) {
    return s0 < s1 ? s1 : s0;
}

} // namespace vo
