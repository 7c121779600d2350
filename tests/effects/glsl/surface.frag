// Harness: a ball of radius 50 model units shaded by an effect's sphere and surface snippets.
#include "host_uniforms.glsl"
struct S25DSurface {
    vec3 normal;
    vec2 screen_px;
    vec2 view_pos;
    vec2 shape_uv;
    vec3 model_pos;
    float time;
    float contour_px;
    float shadow;
    vec4 shadowed;
};
float harness_contour_px;  // the ball's rim distance in pixels, set per fragment by main
float s25d_contour_px_exact() { return harness_contour_px; }
//@s25d:effect
out vec4 frag_color;

void main()
{
    vec2 p = gl_FragCoord.xy / harness_size * 2.0 - 1.0;
    float r2 = dot(p, p);
    if (r2 > 1.0) {
        frag_color = vec4(0.0);
        return;
    }
    vec3 n = vec3(p, sqrt(1.0 - r2));
    S25DSurface s;
    s.normal = n;
    s.screen_px = gl_FragCoord.xy;
    s.view_pos = p * 50.0;
    s.shape_uv = p * 0.5 + 0.5;
    s.model_pos = transpose(s25d_view_rotation) * (n * 50.0);
    s.time = s25d_time;
    harness_contour_px = (1.0 - sqrt(r2)) * 0.5 * min(harness_size.x, harness_size.y);
    s.contour_px = harness_contour_px;
    vec4 lit = effect_sphere(n, vec3(0.0, 0.0, 1.0));
    s.shadow = 0.0;  // the harness casts no shadows
    s.shadowed = lit;
    frag_color = effect_surface(lit, s);
}
