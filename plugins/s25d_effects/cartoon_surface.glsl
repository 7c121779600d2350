// Cartoon outline: an ink line of even width along the shape's contour, measured in pixels
// from the host's distance to the contour (s.contour_px, exact near the line), so it stays one solid line however
// the normal field turns; its inner edge is anti-aliased as a box filter over one pixel, its
// outer edge by the host's fringe. Lines thinner than a pixel fade rather than break up.
// A cast shadow is banded as the light is: its term quantised into the same flat steps, as
// soft as the bands' (docs/PLUGINS.md, "Shadows"); in full shadow the colour the lights that
// cast no shadow give.
float cartoon_shadow_bands(float t) {
    int count = max(p_bands, 2);
    float half_width = 0.5 * p_softness / float(count) + 1e-4;
    float level = 0.0;
    for (int i = 1; i < count; ++i) {
        float edge = float(i) / float(count);
        level += smoothstep(edge - half_width, edge + half_width, t);
    }
    return level / float(count - 1);
}

vec4 effect_surface(vec4 lit, S25DSurface s) {
    lit = mix(lit, s.shadowed, cartoon_shadow_bands(s.shadow));
    if (!p_outline || p_outline_width <= 0.0) {
        return lit;
    }
    float d = s.contour_px;
    if (d > p_outline_width - 6.0 && d < p_outline_width + 1.0) {
        d = s25d_contour_px_exact();  // near the line's inner edge: the grid's estimate is short at sharp tips
    }
    float ink = clamp(min(p_outline_width + 0.5 - d, p_outline_width), 0.0, 1.0);
    return vec4(mix(lit.rgb, p_outline_color.rgb, ink * p_outline_color.a), lit.a);
}
