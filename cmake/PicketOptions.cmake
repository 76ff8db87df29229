# compiler flags shared by every picket target, applied through picket_add_flags(target)
add_library(picket_flags INTERFACE)
# C++ only: the C that idlc generates is compiled into picket_wire too and is not ours to lint
target_compile_options(picket_flags INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference -Wformat=2>)
if(PICKET_WERROR)
  target_compile_options(picket_flags INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()
# gcc 12 at -O3 reports -Wrestrict inside libstdc++'s own std::string copies (char_traits.h memcpy: GCC bug
# 105329, a false positive in every translation unit that concatenates strings), so Release would fail under
# -Werror for code that is correct; the warning stays on for every other compiler and version
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(picket_flags INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()
if(PICKET_SANITIZE)
  target_compile_options(picket_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(picket_flags INTERFACE -fsanitize=address,undefined)
endif()

# warnings for C code we do not own (idlc output) stay off
function(picket_add_flags target)
  target_link_libraries(${target} PRIVATE picket_flags)
endfunction()

# picket_add_parts(a b c): add_subdirectory for each existing subfolder, minus those listed in
# PICKET_SKIP_PARTS (a developer's knob for building one area while another is being written)
set(PICKET_SKIP_PARTS "" CACHE STRING "folders to leave out of the build (developer use)")
macro(picket_add_parts)
  foreach(part ${ARGN})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT part IN_LIST PICKET_SKIP_PARTS)
      add_subdirectory(${part})
    endif()
  endforeach()
endmacro()
