# SPDX-License-Identifier: Apache-2.0
# Run at install time (install(CODE) in CMakeLists.txt) with HRVO_CONFIGS, a list of
# "source|destination relative to the config dir[|text|replacement]", and HRVO_INSTALL_BINDIR.
# Installs each config unless the file is already there: an existing one holds this lab's edits
# and is kept, and the shipped version is written beside it as <name>.dist when it differs. With
# text and replacement, the installed file has `text` (which must be in the source) replaced by
# `replacement`, in which <bindir> is the installed executables' directory. Honours --prefix and
# DESTDIR.
if(CMAKE_INSTALL_PREFIX MATCHES "^/usr(/local)?/*$")
  set(_confdir "/etc/hrvo")
else()
  set(_confdir "${CMAKE_INSTALL_PREFIX}/etc/hrvo")
endif()
if(IS_ABSOLUTE "${HRVO_INSTALL_BINDIR}")
  set(_bindir "${HRVO_INSTALL_BINDIR}")
else()
  set(_bindir "${CMAKE_INSTALL_PREFIX}/${HRVO_INSTALL_BINDIR}")
endif()

foreach(_entry IN LISTS HRVO_CONFIGS)
  string(REPLACE "|" ";" _fields "${_entry}")
  list(GET _fields 0 _source)
  list(GET _fields 1 _relative)
  file(READ "${_source}" _shipped)
  list(LENGTH _fields _count)
  if(_count EQUAL 4)
    list(GET _fields 2 _text)
    list(GET _fields 3 _replacement)
    string(REPLACE "<bindir>" "${_bindir}" _replacement "${_replacement}")
    string(FIND "${_shipped}" "${_text}" _at)
    if(_at EQUAL -1)
      message(FATAL_ERROR "${_source}: '${_text}' not found, to be replaced by '${_replacement}' "
                          "in the installed ${_relative} (deploy/systemd/CMakeLists.txt)")
    endif()
    string(REPLACE "${_text}" "${_replacement}" _shipped "${_shipped}")
  endif()
  set(_destination "$ENV{DESTDIR}${_confdir}/${_relative}")
  get_filename_component(_dir "${_destination}" DIRECTORY)
  file(MAKE_DIRECTORY "${_dir}")
  if(NOT EXISTS "${_destination}")
    message(STATUS "Installing: ${_destination}")
    file(WRITE "${_destination}" "${_shipped}")
    list(APPEND CMAKE_INSTALL_MANIFEST_FILES "${_destination}")
  else()
    file(READ "${_destination}" _installed)
    if(_shipped STREQUAL _installed)
      message(STATUS "Up-to-date: ${_destination}")
    else()
      message(STATUS "Kept (edited): ${_destination}; shipped version: ${_destination}.dist")
      file(WRITE "${_destination}.dist" "${_shipped}")
      list(APPEND CMAKE_INSTALL_MANIFEST_FILES "${_destination}.dist")
    endif()
  endif()
endforeach()
