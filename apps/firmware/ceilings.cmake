# Committed ceilings of the firmware figures (check_figures.cmake, ctest "figures stay within
# the committed ceilings"). A figure past its ceiling fails CI; lower a ceiling when a change
# makes the figure smaller, raise it only with a reason in the commit message.
# Measured values and the commands that produce them: README.md in this folder.
set(AUVLOS_FW_CEILING_m4_core_text_bytes 100000)
