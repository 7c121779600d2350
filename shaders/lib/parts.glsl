// Per-frame part records and contour samples, all in one texture buffer (RGBA32F), uploaded
// once per frame by s25d.render.shaded_pass. Part k's record is texels 4k..4k+3:
//   [0] first segment texel, segment count, first constraint texel, constraint count
//   [1] bounding rectangle in window pixels (x0, y0, x1, y1)
//   [2] opacity, depth (model units), half extent (model units), grid cell size (pixels)
//   [3] fill rule (0 nonzero, 1 even-odd), grid triangles the earlier parts of its batch
//       capture (a geometry pass numbers the part's own from 0), first radius texel,
//       normal field (0 the paper's, 1 shape-aware)
// A segment is two texels (a.xy, b.xy) (mu_a.xy, mu_b.xy); a constraint point one (p.xy, mu.xy);
// a shape-aware part's segment k also has the medial-ball radii of its ends at texel
// first radius + k: (R_a, R_b, 0, 0).
layout(binding = 1) uniform samplerBuffer s25d_samples;

vec4 s25d_part_texel(int part, int row)
{
    return texelFetch(s25d_samples, part * 4 + row);
}

// Whether a point with this winding number is inside part `part` under its fill rule.
bool s25d_part_inside(int part, float winding)
{
    int w = abs(int(round(winding)));
    return s25d_part_texel(part, 3).x > 0.5 ? (w & 1) == 1 : w != 0;
}
