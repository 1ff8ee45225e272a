bl_add_sample(01_reflection main.c mirror.c)
