# swarmplan_target_options(<target>): the warnings every target is built with; and the
# sanitizer flags of the SWARMPLAN_SANITIZE configuration.
function(swarmplan_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(SWARMPLAN_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(SWARMPLAN_SANITIZE)
    # GCC's maybe-uninitialized analysis gives false positives on instrumented CGAL code.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

if(SWARMPLAN_SANITIZE)
  # vptr is off: CGAL's arrangements downcast their face/halfedge bases by design, which the
  # vptr check reports although the objects are of the derived type's layout.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
