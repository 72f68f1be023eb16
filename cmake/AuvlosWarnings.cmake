# auvlos_set_warnings(<target>): the project's warning set, PRIVATE, on our own targets only.
# Never applied to INTERFACE targets, so users of auvlos::core keep their own flags.
set(AUVLOS_WARNING_FLAGS
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion)

function(auvlos_set_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:${AUVLOS_WARNING_FLAGS}>
    $<$<COMPILE_LANG_AND_ID:C,GNU,Clang>:-Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion>)
  if(AUVLOS_WERROR)
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Werror>
                                             $<$<COMPILE_LANG_AND_ID:C,GNU,Clang>:-Werror>)
  endif()
endfunction()
