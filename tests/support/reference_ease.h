#pragma once
// A cubic Bezier easing computed slowly and independently of easedProgress's Newton iteration, for the tests that
// check animations and transitions at stated times.
namespace glint::test {

// y where the Bezier with control points (x1, y1), (x2, y2) has x = t, by 200 bisection steps on the curve parameter.
inline double referenceEase(double x1, double y1, double x2, double y2, double t) {
    const auto bezier = [](double s, double p1, double p2) {
        return 3 * (1 - s) * (1 - s) * s * p1 + 3 * (1 - s) * s * s * p2 + s * s * s;
    };
    double low = 0, high = 1;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (low + high);
        (bezier(mid, x1, x2) < t ? low : high) = mid;
    }
    return bezier(0.5 * (low + high), y1, y2);
}

}  // namespace glint::test
