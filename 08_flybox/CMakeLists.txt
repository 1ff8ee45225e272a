# The sample and the stand-alone emulator program; the protocol and the emulator themselves are
# common/flybox.c and common/flybox_emulator.c (every sample takes --flybox).
bl_add_sample(08_flybox main.c)
add_executable(08_flybox_emulator emulator_main.c)
target_link_libraries(08_flybox_emulator PRIVATE blcommon)
