# dropgrid_target_defaults(target): warnings and sanitizer flags for dropgrid's own targets only.
function(dropgrid_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(DROPGRID_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(DROPGRID_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=undefined
                           -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

if(DROPGRID_SANITIZE)
  # Interface targets and header-only code compiled into tests need the runtime too.
  add_link_options(-fsanitize=address,undefined)
endif()
