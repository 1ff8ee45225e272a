# 01's module, the mirror math and the reflection pass, is shared by 02, 07 and 99.
bl_add_module(bl_mirror SOURCES mirror.c SHADERS mirror_shaders.h mirror.glsl)
bl_add_sample(01_reflection main.c LINKS bl_mirror)
