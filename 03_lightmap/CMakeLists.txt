bl_add_module(bl_lightmap SOURCES lightmap.c SHADERS lightmap_shaders.h lightmap.glsl surface.glsl)
bl_add_sample(03_lightmap main.c LINKS bl_lightmap)
