# luster_target_warnings(target): strict warnings for Luster's own code only;
# third-party headers come in as SYSTEM includes and are not affected.
function(luster_target_warnings target)
  if(MSVC)
    target_compile_options(${target} PRIVATE /W4 $<$<BOOL:${LUSTER_WERROR}>:/WX>)
  else()
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
      -Wnon-virtual-dtor -Wcast-align -Wno-missing-field-initializers
      $<$<BOOL:${LUSTER_WERROR}>:-Werror>)
  endif()
  if(LUSTER_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
