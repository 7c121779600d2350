// Shape pass of a shaded part: the normal field looked up in the material's proxy sphere,
// then the effect's optional per-fragment surface snippet; premultiplied output. With
// S25D_ALBEDO (the unlit sheet of a bake) the effect's effect_albedo gives the colour instead.
#include "lib/window.glsl"
#include "lib/normal_field.glsl"
#include "lib/surface.glsl"
#include "lib/shape_point.glsl"
#include "lib/shadow.glsl"

layout(binding = 2) uniform sampler2D s25d_sphere;
layout(binding = 15) uniform sampler2D s25d_shadow_sphere;  // s25d.render.gl.shadow_pass.SHADOW_SPHERE_UNIT

in vec2 te_nxy;
in vec2 te_px;
in vec3 te_normal;
flat in int te_part;
in float te_winding;
in float te_contour;
#ifdef S25D_FRINGE
in float te_edge;
float s25d_coverage() { return clamp(0.5 - te_edge, 0.0, 1.0); }
#else
float s25d_coverage() { return 1.0; }
#endif

layout(location = 0) out vec4 o_color;
const float S25D_LIGHTLESS_SHADOW = 0.4;  // s25d.render.cpu.shadows.LIGHTLESS_SHADOW

// The distance to the contour of this fragment computed exactly (a loop over the contour's
// segments, final image pixels, positive inside): for snippets that need it where the grid's
// interpolated S25DSurface.contour_px is not accurate enough (near sharp tips), and only there.
float s25d_contour_px_exact()
{
#ifdef S25D_FRINGE
    return te_contour / s25d_image.x;
#else
    return s25d_contour_distance(te_part, te_px) / s25d_image.x;
#endif
}

//@s25d:effect

void main()
{
    if (s25d_coverage() <= 0.0) {
        discard;  // fringe only: leave the stencil unmarked for an overlapping fringe quad
    }
    vec3 n = s25d_complete_normal(te_nxy);
#if defined(S25D_ALBEDO)
    float shadow = 0.0;  // the unlit sheet has no light to take away
    vec4 lit = vec4(0.0);
    vec4 shadowed = vec4(0.0);
#elif !defined(S25D_SHADOWS)
    float shadow = 0.0;  // no light casts shadows this frame (the program built without them)
    vec4 lit = texture(s25d_sphere, n.xy * 0.5 + 0.5);
    vec4 shadowed = lit;
#else
    // The shadow term and the colour in shadow (docs/PLUGINS.md, "Shadows"): the sphere without
    // the shadow-casting lights, or for an effect whose sphere reads no light its colour darkened.
    // Looked up per fragment, not per grid vertex: llvmpipe runs the tessellation stages on one
    // thread and the fragments on all cores.
    float shadow = s25d_shadow_term(te_px);
    vec2 sphere_uv = n.xy * 0.5 + 0.5;
    vec4 lit = vec4(0.0);
    vec4 shadowed = vec4(0.0);
#if defined(S25D_EFFECT_SHADOW) || defined(S25D_LIGHTLESS)
    lit = textureLod(s25d_sphere, sphere_uv, 0.0);  // the effect reads both (or the colour in shadow is lit's)
#else
    if (shadow < 1.0) {
        lit = textureLod(s25d_sphere, sphere_uv, 0.0);  // one level either way; none in a branch may use derivatives
    }
#endif
    if (shadow > 0.0) {
#ifdef S25D_LIGHTLESS
        shadowed = vec4(lit.rgb * S25D_LIGHTLESS_SHADOW, lit.a);
#else
        shadowed = textureLod(s25d_shadow_sphere, sphere_uv, 0.0);
#endif
    } else {
        shadowed = lit;
    }
#ifndef S25D_EFFECT_SHADOW
    // The default; an effect that reads s.shadow blends itself. Each colour is looked up only
    // where the mix takes it: in full shadow (the side turned from the light) that is one look-up.
    lit = mix(lit, shadowed, shadow);
#endif
#endif
#if defined(S25D_HAS_SURFACE) || defined(S25D_ALBEDO)
    S25DSurface s;
    s.normal = n;
    s.screen_px = gl_FragCoord.xy / s25d_image.x;
    s.view_pos = s25d_view_pos_from_px(te_px);
    s.shape_uv = s25d_shape_uv(te_part, te_px);
    s.model_pos = s25d_model_pos(te_part, s.view_pos, n);
    s.time = s25d_time;
    s.contour_px = te_contour / s25d_image.x;
    s.shadow = shadow;
    s.shadowed = shadowed;
#endif
#if defined(S25D_ALBEDO)
    vec4 color = effect_albedo(s);
#elif defined(S25D_HAS_SURFACE)
    vec4 color = effect_surface(lit, s);
#else
    vec4 color = lit;
#endif
    float alpha = clamp(color.a, 0.0, 1.0) * s25d_part_texel(te_part, 2).x * s25d_coverage();
    o_color = vec4(color.rgb * alpha, alpha);
}
