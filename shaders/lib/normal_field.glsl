// Eq. (1)-(3) of the paper with each contour segment weighted by the exact integral of
// 1/r^2 along it (one atan and one log per segment; see s25d/render/contour.py for the
// derivation), plus crease/ridge point samples with a softened, compact 1/r^2 kernel.
// A part whose record asks for the shape-aware field replaces each segment's normal by the
// vote of its medial ball and weights the votes by a soft minimum over how deep the point
// lies in each ball (one atan, one exp, one sqrt per segment; see s25d/render/medial.py).
#include "lib/host.glsl"
#include "lib/parts.glsl"

const float S25D_MIN_DISTANCE_PX = 1e-3;
const float S25D_SHAPE_SOFTNESS = 0.25;  // s25d.render.medial.SOFTNESS

// Squared distance from a point to a contour segment taken as the circular arc its end
// normals describe: it bulges off the chord by about 4*sag*t*(1-t), sag = len/2*tan(turn/4)
// (half-angle formulas from the normals' sum and difference), so curves do not read as
// polygons. `s0`, `s1`: the segment's ends along `u` from the point; `cross_du`: the
// point's signed distance to the chord's line (as s25d_normal_xy computes them).
float s25d_arc_distance2(vec2 u, float len, float s0, float s1, float cross_du, vec4 mu)
{
    float beyond = max(s0, 0.0) + max(-s1, 0.0);  // along the line, past an end
    float t = clamp(-s0 / len, 0.0, 1.0);
    vec2 turn = mu.zw - mu.xy;
    float tan_quarter = 0.5 * length(turn) / (1.0 + 0.5 * length(mu.xy + mu.zw));
    float sag = 2.0 * len * sign(dot(turn, u)) * tan_quarter * t * (1.0 - t);
    float outward = dot(mu.xy + mu.zw, vec2(u.y, -u.x)) < 0.0 ? cross_du : -cross_du;
    float off = outward - sag;
    return beyond * beyond + off * off;
}

// The distance (target pixels) from p to the contour of part `part`, per fragment: what
// s25d_normal_xy's `distance` gives per grid vertex, without the grid's interpolation.
float s25d_contour_distance(int part, vec2 p)
{
    ivec4 range = ivec4(s25d_part_texel(part, 0));
    float nearest2 = 1e30;
    int end = range.x + 2 * range.y;
    for (int i = range.x; i < end; i += 2) {
        vec4 ends = texelFetch(s25d_samples, i);
        vec2 ab = ends.zw - ends.xy;
        float len = max(length(ab), 1e-6);
        vec2 u = ab / len;
        vec2 d = ends.xy - p;
        float s0 = dot(d, u);
        nearest2 = min(nearest2, s25d_arc_distance2(u, len, s0, s0 + len, d.x * u.y - d.y * u.x, texelFetch(s25d_samples, i + 1)));
    }
    return sqrt(nearest2);
}

// One contour segment seen from a point: what both fields' sums need of it.
struct S25DSegmentView {
    vec4 ends;   // a.xy, b.xy
    vec4 mu;     // mu_a.xy, mu_b.xy
    float len;
    float s0;    // a's coordinate along the segment from the point (b's is s0 + len)
    float h;     // the point's distance to the segment's line (at least S25D_MIN_DISTANCE_PX)
    float i0;    // the integral of 1/r^2 along the segment
};

// Segment i (its first texel) seen from p; adds its signed angle to `turning` and keeps the
// least squared distance to it in `nearest2`.
S25DSegmentView s25d_segment_view(int i, vec2 p, inout float turning, inout float nearest2)
{
    S25DSegmentView seg;
    seg.ends = texelFetch(s25d_samples, i);
    seg.mu = texelFetch(s25d_samples, i + 1);
    vec2 ab = seg.ends.zw - seg.ends.xy;
    seg.len = max(length(ab), 1e-6);
    vec2 u = ab / seg.len;
    vec2 d = seg.ends.xy - p;
    seg.s0 = dot(d, u);
    float s1 = seg.s0 + seg.len;
    float cross_du = d.x * u.y - d.y * u.x;
    seg.h = max(abs(cross_du), S25D_MIN_DISTANCE_PX);
    nearest2 = min(nearest2, s25d_arc_distance2(u, seg.len, seg.s0, s1, cross_du, seg.mu));
    float angle = atan(seg.h * seg.len, seg.h * seg.h + seg.s0 * s1);
    seg.i0 = angle / seg.h;
    turning += cross_du < 0.0 ? -angle : angle;
    return seg;
}

// Eq. (1)'s contour sum over the part's segments: sum of mu / r^2 (the normal linear along
// each segment) in .xy, omega (eq. (2)) in .z.
vec3 s25d_paper_sum(ivec4 range, vec2 p, inout float turning, inout float nearest2)
{
    vec3 sum = vec3(0.0);
    int end = range.x + 2 * range.y;
    for (int i = range.x; i < end; i += 2) {
        S25DSegmentView seg = s25d_segment_view(i, p, turning, nearest2);
        float s1 = seg.s0 + seg.len;
        float h2 = seg.h * seg.h;
        float i1 = 0.5 * log((s1 * s1 + h2) / (seg.s0 * seg.s0 + h2));
        sum.xy += seg.mu.xy * seg.i0 + (seg.mu.zw - seg.mu.xy) * ((i1 - seg.s0 * seg.i0) / seg.len);
        sum.z += seg.i0;
    }
    return sum;
}

// The shape-aware contour term, in the same form as s25d_paper_sum: the medial votes' weighted
// mean times omega in .xy, omega in .z. `radius_texel` holds the part's first segment's radii.
vec3 s25d_shape_aware_sum(ivec4 range, int radius_texel, vec2 p, inout float turning, inout float nearest2)
{
    vec2 vote_sum = vec2(0.0);
    float vote_omega = 0.0;
    float omega = 0.0;
    float depth_min = 1e6;  // the least |nu| so far: the soft minimum's reference
    int end = range.x + 2 * range.y;
    for (int i = range.x; i < end; i += 2) {
        S25DSegmentView seg = s25d_segment_view(i, p, turning, nearest2);
        omega += seg.i0;
        vec2 radii = texelFetch(s25d_samples, radius_texel + (i - range.x) / 2).xy;
        vec2 ca = seg.ends.xy - radii.x * seg.mu.xy;
        vec2 piece = seg.ends.zw - radii.y * seg.mu.zw - ca;
        float t = clamp(dot(p - ca, piece) / max(dot(piece, piece), 1e-12), 0.0, 1.0);
        vec2 nu = (p - ca - t * piece) / mix(radii.x, radii.y, t);
        float x = length(nu);
        if (x < depth_min) {
            float rescale = exp((x - depth_min) / S25D_SHAPE_SOFTNESS);
            vote_sum *= rescale;
            vote_omega *= rescale;
            depth_min = x;
        }
        float w = seg.i0 * exp((depth_min - x) / S25D_SHAPE_SOFTNESS);
        vote_sum += nu * (w / max(x, 1.0));
        vote_omega += w;
    }
    return vec3(vote_sum / max(vote_omega, 1e-30) * omega, omega);  // eq. (2)'s weight against the creases
}

// The propagated n_xy at window position p (pixels) for part `part`, by the field its record
// names; `winding` gets the winding number of the contour around p (the signed angles summed;
// 0 outside) and `distance` the distance from p to the nearest contour segment (target
// pixels, unsigned).
vec2 s25d_normal_xy(int part, vec2 p, out float winding, out float distance)
{
    ivec4 range = ivec4(s25d_part_texel(part, 0));
    vec4 record = s25d_part_texel(part, 3);
    float turning = 0.0;
    float nearest2 = 1e30;
    vec3 contour = record.w > 0.5 ? s25d_shape_aware_sum(range, int(record.z), p, turning, nearest2)
                                  : s25d_paper_sum(range, p, turning, nearest2);
    vec2 sum = contour.xy;
    float omega = contour.z;
    winding = turning / 6.28318530718;
    distance = sqrt(nearest2);
    int cend = range.z + range.w;
    for (int i = range.z; i < cend; ++i) {
        vec4 c = texelFetch(s25d_samples, i);
        vec2 d = p - c.xy;
        float r2 = dot(d, d) + s25d_image.y * s25d_image.y;
        float fade = max(1.0 - r2 / (s25d_grid.w * s25d_grid.w), 0.0);
        float w = fade * fade / r2;
        sum += c.zw * w;
        omega += w;
    }
    return sum / max(omega, 1e-30);
}

// Eq. (3), with n_xy scaled back to unit length where it exceeds it.
vec3 s25d_complete_normal(vec2 nxy)
{
    float len = length(nxy);
    if (len > 1.0) {
        nxy /= len;
    }
    return vec3(nxy, sqrt(max(1.0 - dot(nxy, nxy), 0.0)));
}
