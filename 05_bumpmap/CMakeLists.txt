bl_add_module(bl_emboss SOURCES emboss.c SHADERS bump_shaders.h bump.glsl)
bl_add_sample(05_bumpmap main.c LINKS bl_emboss)
