// A painterly stroke as the marching pass writes it and the drawing pass reads it
// (render/painterly/painterly.cpp), and its backbone: an arc from the anchor.
struct StrokeOut {
    vec4 frame;   // x, y (pixels, y up), direction x, y
    vec4 shape;   // thickness, length backward, length forward (both marched), curvature (1/px)
    vec4 color;   // linear RGB, visible (1 or 0)
    vec4 extra;   // eye depth, full length, noise seed, unused
};

// The point at arc length s along the arc leaving `origin` in direction `dir` with curvature
// kappa (turning toward the left normal).
vec2 backbone(vec2 origin, vec2 dir, float kappa, float s) {
    vec2 nrm = vec2(-dir.y, dir.x);
    if (abs(kappa * s) < 1e-4) return origin + dir * s;
    return origin + dir * (sin(kappa * s) / kappa) + nrm * ((1.0 - cos(kappa * s)) / kappa);
}
