# cmake -DROOT=<repo> -P CheckIncludeDirection.cmake
# Fails when a file includes a header of a module it must not depend on: the layers (core never
# includes renderer/ or app/, renderer never app/) and core's inner order (core/matterport/ reads
# the Matterport3D files and knows nothing of core/world/, which builds on it; the method's
# modules never name the generated world: they reach the data through core/data/data_profile.h,
# DESIGN.md section 2's dataset seam).
set(rules
    "core|renderer/,app/"
    "renderer|app/"
    "core/matterport|core/world/,core/search/,core/field/"
    "core/field|core/synthhouse/"
    "core/eval|core/synthhouse/"
    "core/features|core/synthhouse/"
    "core/search|core/synthhouse/")
foreach(rule ${rules})
  string(REPLACE "|" ";" parts "${rule}")
  list(GET parts 0 dir)
  list(GET parts 1 forbidden)
  string(REPLACE "," "|" forbidden_regex "${forbidden}")
  file(GLOB_RECURSE files "${ROOT}/${dir}/*.h" "${ROOT}/${dir}/*.cpp")
  foreach(f ${files})
    file(STRINGS "${f}" lines REGEX "^#include \"")
    foreach(line ${lines})
      if(line MATCHES "^#include \"(${forbidden_regex})")
        message(FATAL_ERROR "${f}: ${line} (${dir}/ must not include ${forbidden})")
      endif()
    endforeach()
  endforeach()
  message(STATUS "${dir}/: includes none of ${forbidden}")
endforeach()
