#pragma once
// The textbook segment integral in plain double, as a baseline for the stability report (the
// integrator's "float-only" variant): the same model and the same pieces as
// render/integrator.h, but written the way the formulas read: opacity 1 - exp(-D), the constant
// piece's colour weight (1 - exp(-A)) / A - exp(-A), and for linear extinction the closed forms
// with erf (rising) and erfi (falling, its Taylor series) of the completed square, with no
// expm1, no scaled complementary error function and no series for small depths. Approximate,
// and known to cancel, overflow or divide by zero; for the report only.
#include "render/integrator.h"
#include "render/transfer_function.h"

namespace vo::stability {

// One linear piece of optical depths A (front) and B (back), in units of its length: the front
// and back colour weights and the opacity (as render/integrator.h's EmissionWeights).
EmissionWeights naive_weights(double depth_front, double depth_back);

// The segment from s0 (near) to s1 over `length`, split at the control points between them and
// composited front to back, every piece by naive_weights.
SegmentRGBA naive_segment(const TransferFunction& tf, double s0, double s1, double length);

} // namespace vo::stability
