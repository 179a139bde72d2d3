# SPDX-License-Identifier: Apache-2.0
# hrvo::run_logs: the headers of the CSV logs that the simulator and the bridge write and the
# launcher (hrvo-lab) reads, one spelling for both sides. Header only.
add_library(hrvo_run_logs INTERFACE)
add_library(hrvo::run_logs ALIAS hrvo_run_logs)
target_include_directories(hrvo_run_logs INTERFACE include)
