bl_add_sample(05_bumpmap main.c emboss.c)
bl_embed_shaders(05_bumpmap bump_shaders.h bump.glsl)
