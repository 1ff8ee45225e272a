# flybox.c and emulator.c are built into blcommon (every sample takes --flybox); the sample and
# the stand-alone emulator here.
bl_add_sample(08_flybox main.c)
add_executable(08_flybox_emulator emulator_main.c)
target_link_libraries(08_flybox_emulator PRIVATE blcommon)
