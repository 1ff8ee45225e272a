# The sample and the stand-alone emulator program; the protocol and the emulator themselves are
# common/flybox.c and common/flybox_emulator.c (every sample takes --flybox).
bl_add_sample(08_flybox main.c)
if(NOT BL_WEB) # a pseudo-terminal's program: the page runs the emulator in-process (--flybox sim)
  add_executable(08_flybox_emulator emulator_main.c)
  target_link_libraries(08_flybox_emulator PRIVATE blcommon)
endif()
