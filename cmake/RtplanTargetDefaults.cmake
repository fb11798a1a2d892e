# rtplan_target_defaults(<target>): the language standard, our warnings (always PRIVATE) and
# the optional sanitizers. Every rtplan target calls it; nothing is set directory-wide.
function(rtplan_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE
      -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
      -Wnon-virtual-dtor -Woverloaded-virtual -Wold-style-cast)
    if(RTPLAN_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
    if(RTPLAN_SANITIZERS)
      target_compile_options(${target} PUBLIC
        -fsanitize=${RTPLAN_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
      target_link_options(${target} PUBLIC -fsanitize=${RTPLAN_SANITIZERS})
    endif()
  endif()
endfunction()
