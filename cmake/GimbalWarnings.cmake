# gimbal_set_warnings(<target>): the one place warning flags for gimbal's own code are set.
function(gimbal_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion)
  if(GIMBAL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
