// MatCap albedo: the picture holds the lighting, so the base colour is its mean over the
// lit ball (five lookups in a coarse mip level, inside the disc), times the tint.
vec4 effect_albedo(S25DSurface s) {
    float level = max(log2(float(textureSize(p_image, 0).x)) - 3.0, 0.0);
    vec3 sum = textureLod(p_image, vec2(0.5), level).rgb;
    sum += textureLod(p_image, vec2(0.25, 0.5), level).rgb + textureLod(p_image, vec2(0.75, 0.5), level).rgb;
    sum += textureLod(p_image, vec2(0.5, 0.25), level).rgb + textureLod(p_image, vec2(0.5, 0.75), level).rgb;
    return vec4(sum / 5.0 * p_tint.rgb, p_tint.a);
}
