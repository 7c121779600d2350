// Gooch: cool-to-warm tone shading (Gooch et al. 1998), luminance replaced by hue so that
// shadows stay readable; optional white highlight and dark silhouette edge.
vec4 effect_sphere(vec3 n, vec3 v) {
    // Without a light (a model with none, or the host's sphere in full shadow) all is cool.
    bool lit = s25d_light_count > 0;
    vec3 l = lit ? s25d_light_dir[0] : vec3(0.0, 0.0, 1.0);
    vec3 cool = p_cool.rgb + p_alpha * p_color.rgb;
    vec3 warm = p_warm.rgb + p_beta * p_color.rgb;
    float t = lit ? clamp(0.5 + 0.5 * p_spread * (dot(n, l) - p_balance), 0.0, 1.0) : 0.0;
    vec3 color = mix(cool, warm, t);
    if (p_highlight && lit) {
        float s = pow(max(dot(reflect(-l, n), v), 0.0), 40.0);
        color = mix(color, vec3(1.0), smoothstep(0.45, 0.55, s));
    }
    if (p_edges) {
        color *= 1.0 - 0.8 * smoothstep(0.9, 1.0, length(n.xy));
    }
    return vec4(clamp(color, 0.0, 1.0), p_color.a);
}
