// Animated texture albedo: the moving pattern itself, at the frame's time, unshaded.
vec4 effect_albedo(S25DSurface s) {
    vec4 pattern = effect_surface(vec4(1.0), s);
    return vec4(pattern.rgb, 1.0);
}
