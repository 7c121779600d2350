// The shadow block of s25d.render.gl.shadow_pass (see lib/shadow.glsl), for every stage that reads it.
// The block's layout is fixed by s25d.render.cpu.shadows.pack_shadows: change both together.

const int S25D_MAX_SHADOW_LIGHTS = 4;
const float S25D_SLOPE_FLOOR = 0.2;  // n_z below this (the rim) is taken as this in slopes

layout(std140, binding = 1) uniform S25DShadows {
    vec4 s25d_shadow_light[S25D_MAX_SHADOW_LIGHTS];  // xyz: view space, toward the light; w: penumbra per unit of distance
    vec4 s25d_shadow_weight[S25D_MAX_SHADOW_LIGHTS]; // x: strength times the light's share, y: longest march (target px), z: steps
    vec4 s25d_relief_info;                            // x: relief texels per target px, y: highest relief, z: bias (model units), w: relief pass level scale
    vec4 s25d_map_info;                               // x: shadow map texels per target px
    vec4 s25d_relief_box;                             // where the relief was drawn (target px x0, y0, x1, y1)
    int s25d_shadow_count;                            // 0: no light casts shadows (nothing is sampled)
};
