// What a surface snippet sees of each fragment (docs/DEVELOPING.md, the GLSL contract).
struct S25DSurface {
    vec3 normal;     // view space, unit
    vec2 screen_px;  // window coordinates in pixels
    vec2 view_pos;   // view-plane position in model units
    vec2 shape_uv;   // position in the shape's bounding rectangle, [0, 1]^2
    vec3 model_pos;  // approximate object-space position (turns with the model)
    float time;
    float contour_px;  // distance to the shape's contour in final image pixels, positive inside
    float shadow;      // cast and self shadow: 0 in full light, 1 in full shadow (lib/shadow.glsl)
    vec4 shadowed;     // the proxy sphere's colour with the shadow-casting lights left out
};
