// Tessellation levels from the patch's size in pixels over its part's cell size (cell_px, or
// less so that the part's longest side gets min_level cells, as the paper sizes the grid by
// the longest side), one level per direction so that cells stay square, clamped to
// [1, GL_MAX_TESS_GEN_LEVEL]: computed on the CPU (s25d.render.grid.patch_level) and given
// with the patch, so that the triangles drawn are exactly the ones the CPU counts.
layout(vertices = 1) out;

in vec4 vc_rect[];
flat in int vc_part[];
in vec2 vc_levels[];
patch out vec4 tc_rect;
patch out int tc_part;

void main()
{
    vec2 level = vc_levels[0];
    gl_TessLevelOuter[0] = level.y;  // the edge u = 0 runs along v
    gl_TessLevelOuter[1] = level.x;  // the edge v = 0 runs along u
    gl_TessLevelOuter[2] = level.y;
    gl_TessLevelOuter[3] = level.x;
    gl_TessLevelInner[0] = level.x;
    gl_TessLevelInner[1] = level.y;
    tc_rect = vc_rect[0];
    tc_part = vc_part[0];
}
