# SPDX-License-Identifier: Apache-2.0
# Header-only basics every library may use: the one assert macro and the guard of every main.
add_library(hrvo_base INTERFACE)
add_library(hrvo::base ALIAS hrvo_base)
target_include_directories(hrvo_base INTERFACE include)
