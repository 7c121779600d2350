// Fur geometry pass: per grid triangle inside the shape, the effect's effect_geometry()
// grows strands through s25d_emit_strand(); each strand is one thin triangle from a root
// of `s25d_strand_width_px` pixels' width to a point tip. Runs after the shape's fill, unclipped.
#include "lib/window.glsl"
#include "lib/normal_field.glsl"
#include "lib/shape_point.glsl"
#include "lib/shadow.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 48) out;

const int S25D_MAX_STRANDS = 16;

layout(binding = 2) uniform sampler2D s25d_sphere;
layout(binding = 15) uniform sampler2D s25d_shadow_sphere;  // s25d.render.gl.shadow_pass.SHADOW_SPHERE_UNIT
uniform float s25d_strand_width_px;  // strand root width in target pixels
uniform int s25d_fill_rule;  // 0 nonzero, 1 even-odd

in vec2 te_nxy[];
in vec2 te_px[];
in vec3 te_normal[];
flat in int te_part[];
in float te_winding[];

out vec4 g_color;

struct S25DGrid {
    vec2 view_pos[3];
    vec3 normal[3];
    vec2 shape_uv[3];
    vec3 model_pos[3];
    vec4 lit[3];
    float px_per_unit;
    int primitive_id;
    float time;
};

int s25d_strands_emitted = 0;
float s25d_strand_shade = 1.0;  // the triangle's light left by cast shadows (lib/shadow.glsl), 1 unshadowed

vec2 s25d_px_from_view(vec2 view_pos)
{
    return (view_pos - s25d_view_from_px.yz) / s25d_view_from_px.x;
}

void s25d_emit_strand(vec2 root_view_pos, vec3 direction, float length_units, vec4 root_color, vec4 tip_color)
{
    if (s25d_strands_emitted >= S25D_MAX_STRANDS) {
        return;
    }
    s25d_strands_emitted += 1;
    vec2 root = s25d_px_from_view(root_view_pos);
    vec2 tip = s25d_px_from_view(root_view_pos + direction.xy * length_units);
    vec2 axis = tip - root;
    float len = length(axis);
    vec2 side = len > 1e-4 ? vec2(-axis.y, axis.x) / len : vec2(1.0, 0.0);
    vec2 half_width = side * (0.5 * s25d_strand_width_px);
    root_color.rgb *= s25d_strand_shade;
    tip_color.rgb *= s25d_strand_shade;
    g_color = vec4(root_color.rgb * root_color.a, root_color.a);
    gl_Position = s25d_clip_from_px(root - half_width);
    EmitVertex();
    gl_Position = s25d_clip_from_px(root + half_width);
    EmitVertex();
    g_color = vec4(tip_color.rgb * tip_color.a, tip_color.a);
    gl_Position = s25d_clip_from_px(tip);
    EmitVertex();
    EndPrimitive();
}

float s25d_luminance_of(vec3 rgb)
{
    return dot(rgb, vec3(0.2126, 0.7152, 0.0722));
}

//@s25d:effect

bool s25d_triangle_inside()
{
    float winding = round((te_winding[0] + te_winding[1] + te_winding[2]) / 3.0);
    return s25d_fill_rule == 1 ? mod(abs(winding), 2.0) > 0.5 : abs(winding) > 0.5;
}

void main()
{
    if (!s25d_triangle_inside()) {
        return;
    }
    S25DGrid g;
    int part = te_part[0];
    for (int i = 0; i < 3; ++i) {
        vec3 n = s25d_complete_normal(te_nxy[i]);
        g.view_pos[i] = s25d_view_pos_from_px(te_px[i]);
        g.normal[i] = n;
        g.shape_uv[i] = s25d_shape_uv(part, te_px[i]);
        g.model_pos[i] = s25d_model_pos(part, g.view_pos[i], n);
        g.lit[i] = texture(s25d_sphere, n.xy * 0.5 + 0.5);
    }
    g.px_per_unit = s25d_view_from_px.w / s25d_image.x;
    // This part's own triangle number, from 0 however it was batched (parts.glsl, record texel 3).
    g.primitive_id = gl_PrimitiveIDIn - int(s25d_part_texel(part, 3).y);
    g.time = s25d_time;
    // Strands in a cast shadow keep the share of their light that the proxy spheres keep there.
    vec2 centre_px = (te_px[0] + te_px[1] + te_px[2]) / 3.0;
    vec3 centre_n = s25d_complete_normal((te_nxy[0] + te_nxy[1] + te_nxy[2]) / 3.0);
    float shadow = s25d_shadow_term(centre_px);
    if (shadow > 0.0) {
        float lit = s25d_luminance_of(texture(s25d_sphere, centre_n.xy * 0.5 + 0.5).rgb);
        float dark = s25d_luminance_of(texture(s25d_shadow_sphere, centre_n.xy * 0.5 + 0.5).rgb);
        s25d_strand_shade = mix(1.0, clamp(dark / max(lit, 1e-3), 0.0, 1.0), shadow);
    }
    effect_geometry(g);
}
