# The web build's part of the build (docs/DESIGN.md section 9): each sample links to
# <build-web>/site/<sample>.js and .wasm, gets its page <sample>.html (its README beside its live
# frame, scripts/readme_html.py over web/sample.html.in), and index.html lists them all. site/
# holds what the pages need and nothing else (no CMake files, no libraries): it is what is served.
# The page's script, style and icon (web/bumplogo.js, web/bumplogo.css, web/favicon.svg) are shared.
# emcc runs the python3 on the PATH and, to optimise, node with Debian's node modules: both named
# for every compile and link, so a build needs no environment of its own (another python3 or node
# earlier on the PATH, pyenv's or nodesource's, lacks what emcc needs).
set(launcher env NODE_PATH=/usr/share/nodejs)
if(EXISTS /usr/bin/python3)
  list(APPEND launcher EMSDK_PYTHON=/usr/bin/python3)
endif()
set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
set(CMAKE_C_LINKER_LAUNCHER ${launcher})
set(BL_WEB_LINK_OPTIONS
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sINVOKE_RUN=0 -sEXIT_RUNTIME=0 -sENVIRONMENT=web
  "-sEXPORTED_RUNTIME_METHODS=['callMain','FS','ccall','UTF8ToString']"
  "-sEXPORTED_FUNCTIONS=['_main','_bl_web_describe','_bl_web_state','_bl_web_key','_bl_web_set']")
set(BL_WEB_SAMPLES "" CACHE INTERNAL "")
set(BL_SITE ${CMAKE_BINARY_DIR}/site)

# A shipped data file, at its path under the page's virtual file system (bl_install_path: /share/...).
# SHELL: keeps each --preload-file (CMake would fold repeated options into one); the quotes keep
# a path with a space (a learner's "~/My Projects") one argument.
function(bl_web_data target source virtual)
  target_link_options(${target} PRIVATE "SHELL:--preload-file \"${source}@${virtual}\"")
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${source})
endfunction()

function(bl_web_page name)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${BL_SITE} SUFFIX ".js")
  target_link_options(${name} PRIVATE ${BL_WEB_LINK_OPTIONS})
  # The page's title and summary from the sample's own descriptor, and its README's first image as
  # the thumbnail of the index.
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/main.c main_c)
  string(REGEX MATCH "\\.name = \"${name}\",[ \n]*\\.summary = \"([^\"]*)\"" _ "${main_c}")
  if(NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "${name}/main.c: no .name = \"${name}\", .summary = \"...\" for its page")
  endif()
  set(SAMPLE ${name})
  set(summary_text "${CMAKE_MATCH_1}")
  string(REPLACE "&" "&amp;" SUMMARY "${CMAKE_MATCH_1}")
  string(REPLACE "<" "&lt;" SUMMARY "${SUMMARY}")
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/README.md readme)
  string(REGEX MATCH "\\((images/[^)]*\\.png)\\)" _ "${readme}")
  set(thumb "${CMAKE_MATCH_1}")
  if(thumb)
    configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${thumb} ${BL_SITE}/thumbs/${name}.png COPYONLY)
    set(thumb "thumbs/${name}.png")
  endif()
  # The page: the tutorial rendered to HTML by Python-Markdown beside the live frame
  # (scripts/readme_html.py), its images copied beside it; made again when the README, an image,
  # the sample's option table or the template changes.
  file(GLOB_RECURSE images CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/images/* ${PROJECT_SOURCE_DIR}/report/*.svg)
  add_custom_command(OUTPUT ${BL_SITE}/${name}.html
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/readme_html.py ${CMAKE_CURRENT_SOURCE_DIR}
            ${PROJECT_SOURCE_DIR}/web/sample.html.in ${BL_SITE}/${name}.html "${summary_text}"
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/README.md ${CMAKE_CURRENT_SOURCE_DIR}/main.c ${images}
            ${PROJECT_SOURCE_DIR}/web/sample.html.in ${PROJECT_SOURCE_DIR}/scripts/readme_html.py
    COMMENT "The page of ${name}: its README beside its frame" VERBATIM)
  add_custom_target(${name}_page ALL DEPENDS ${BL_SITE}/${name}.html)
  set(BL_WEB_SAMPLES "${BL_WEB_SAMPLES};${name}|${SUMMARY}|${thumb}" CACHE INTERNAL "")
endfunction()

# After every sample's folder: the index and the shared files.
function(bl_web_index)
  set(ITEMS "")
  foreach(entry ${BL_WEB_SAMPLES})
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 1 summary)
    list(LENGTH parts n)
    set(img "<span class=\"nothumb\">no picture</span>")
    if(n GREATER 2)
      list(GET parts 2 thumb)
      if(thumb)
        set(img "<img src=\"${thumb}\" alt=\"\" width=\"240\">")
      endif()
    endif()
    string(APPEND ITEMS "  <li><a href=\"${name}.html\">${img}<b>${name}</b></a><p>${summary}</p></li>\n")
  endforeach()
  configure_file(${PROJECT_SOURCE_DIR}/web/index.html.in ${BL_SITE}/index.html @ONLY)
  # The glossary, served with the site: every page's terms link to their entries there.
  add_custom_command(OUTPUT ${BL_SITE}/glossary.html
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/readme_html.py ${PROJECT_SOURCE_DIR}/docs/glossary.md
            ${PROJECT_SOURCE_DIR}/web/doc.html.in ${BL_SITE}/glossary.html "the words the tutorials use"
    DEPENDS ${PROJECT_SOURCE_DIR}/docs/glossary.md ${PROJECT_SOURCE_DIR}/web/doc.html.in
            ${PROJECT_SOURCE_DIR}/scripts/readme_html.py
    COMMENT "The glossary's page" VERBATIM)
  add_custom_target(glossary_page ALL DEPENDS ${BL_SITE}/glossary.html)
  foreach(f bumplogo.js bumplogo.css favicon.svg)
    configure_file(${PROJECT_SOURCE_DIR}/web/${f} ${BL_SITE}/${f} COPYONLY)
  endforeach()
endfunction()
