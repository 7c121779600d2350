// Fur albedo: the fibres of the surface snippet over the skin, unlit (the skin colour passed
// as the light, so the fibres take their own colours unshaded). The strands of the geometry
// stage are not drawn in the albedo sheet.
vec4 effect_albedo(S25DSurface s) {
    return effect_surface(vec4(p_skin_color.rgb, 1.0), s);
}
