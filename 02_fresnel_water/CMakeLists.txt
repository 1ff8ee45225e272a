# The water (reflected channel, Fresnel surface, refraction) builds on 01's mirror math.
bl_add_module(bl_water SOURCES water.c fresnel.c SHADERS water_shaders.h water.glsl LINKS bl_mirror)
bl_add_sample(02_fresnel_water main.c LINKS bl_water)
