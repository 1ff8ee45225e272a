bl_add_sample(03_lightmap main.c lightmap.c)
bl_embed_shaders(03_lightmap lightmap_shaders.h lightmap.glsl surface.glsl)
