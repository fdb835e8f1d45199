# sextant_register_firmware_app(NAME LIBRARY lib HEADER "path/in/include.hpp"
#                               PROFILES name=Type [name=Type ...])
# An application offers its firmware profiles to the images
# (firmware/images.cmake): the library to link, the header that defines the
# profiles and one C++ type per profile name.
function(sextant_register_firmware_app name)
  cmake_parse_arguments(ARG "" "LIBRARY;HEADER" "PROFILES" ${ARGN})
  if(NOT ARG_LIBRARY OR NOT ARG_HEADER OR NOT ARG_PROFILES)
    message(FATAL_ERROR "sextant_register_firmware_app(${name}): LIBRARY, HEADER and PROFILES are required")
  endif()
  set_property(GLOBAL APPEND PROPERTY SEXTANT_FIRMWARE_APPS ${name})
  set_property(GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${name}_LIBRARY ${ARG_LIBRARY})
  set_property(GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${name}_HEADER ${ARG_HEADER})
  foreach(pair ${ARG_PROFILES})
    string(REPLACE "=" ";" kv ${pair})
    list(GET kv 0 profile)
    list(GET kv 1 type)
    set_property(GLOBAL APPEND PROPERTY SEXTANT_FIRMWARE_APP_${name}_PROFILES ${profile})
    set_property(GLOBAL PROPERTY SEXTANT_FIRMWARE_APP_${name}_PROFILE_${profile} ${type})
  endforeach()
endfunction()
