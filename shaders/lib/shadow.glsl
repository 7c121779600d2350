// Cast shadows and self-shadowing (s25d.render.gl.shadow_pass), as the shape pass reads them per
// fragment and the fur pass per strand: the shadow term of the visible surface at a target pixel,
// from the shadow map that core/shadow_map.frag marched for this frame (lib/shadow_march.glsl),
// filtered bilinearly.
#include "lib/host.glsl"
#include "lib/shadow_block.glsl"

layout(binding = 14) uniform sampler2D s25d_shadow_map;  // s25d.render.gl.shadow_pass.SHADOW_MAP_UNIT

// 0 in full light, 1 where every shadow-casting light is blocked at full strength.
// Programs are built without S25D_SHADOWS for frames where no light casts shadows: the term is
// 0 there, and what reads it is compiled out (no look-ups, no per-vertex work).
float s25d_shadow_term(vec2 px)
{
#ifndef S25D_SHADOWS
    return 0.0;
#else
    if (s25d_shadow_count == 0) {
        return 0.0;
    }
    return textureLod(s25d_shadow_map, px / s25d_viewport_px, 0.0).r;  // one level, read in every stage
#endif
}
