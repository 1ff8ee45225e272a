# 07 shows the resize on 02's water scene.
bl_add_module(bl_dvr SOURCES dvr.c SHADERS dvr_shaders.h dvr.glsl)
bl_add_sample(07_dvr main.c LINKS bl_dvr bl_water)
