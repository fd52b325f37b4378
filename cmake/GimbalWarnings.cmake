# gimbal_set_warnings(<target>): the one place warning flags for gimbal's own code are set,
# and, with GIMBAL_SANITIZE (e.g. address,undefined), the sanitizers of that target: only
# gimbal's own targets are instrumented, never a parent project's.
function(gimbal_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # GoogleTest's TYPED_TEST_SUITE(Name, Types) leaves its variadic tail empty.
    target_compile_options(${target} PRIVATE -Wno-gnu-zero-variadic-macro-arguments)
  endif()
  if(GIMBAL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(GIMBAL_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${GIMBAL_SANITIZE}
                           -fno-omit-frame-pointer -fno-sanitize-recover=all)
    get_target_property(_type ${target} TYPE)
    if(_type STREQUAL "STATIC_LIBRARY")
      # An archive is not linked; whatever links it needs the sanitizer runtime.
      target_link_options(${target} INTERFACE $<BUILD_INTERFACE:-fsanitize=${GIMBAL_SANITIZE}>)
    else()
      target_link_options(${target} PRIVATE -fsanitize=${GIMBAL_SANITIZE})
    endif()
  endif()
endfunction()
