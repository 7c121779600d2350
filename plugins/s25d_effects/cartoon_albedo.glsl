// Cartoon albedo: the lit colour, unlit, with the outline's ink (the outline is drawn, not lit).
vec4 effect_albedo(S25DSurface s) {
    return effect_surface(p_color, s);
}
