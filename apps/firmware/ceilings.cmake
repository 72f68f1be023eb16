# Committed ceilings of the firmware figures (check_figures.cmake, ctest "figures stay within
# the committed ceilings"). A figure past its ceiling fails CI; lower a ceiling when a change
# makes the figure smaller, raise it only with a reason in the commit message.
# Set about 10 % above the figures measured at -O2 (README.md in this folder has the figures,
# the goals and the commands). .data and .bss of the core are 0 by design: no global state.
# The core object is the whole Mission tick, LQR heading design (DARE) and depth hold
# included, since the images select the laws at run time through the parameters.
# Raised with the Mission (one object for every front end): the tick now includes the
# navigation-health check (two distances and a copy of the sample per tick) and the core the
# line and orbit vector fields. Measured then (M4 / M7): .text 30336 / 32448 B, tick mean
# 2351 / 2660 and worst 2784 / 3265 instructions, painted stack 728 / 1120 B. The phased
# divergence monitor then took M7's largest frame (Mission::setParams) to 1904 B and its
# painted stack to 1192 B. Turn anticipation (a wheel-over distance per leg, the turn radius
# in the guidance parameters) took the painted stacks to 808 B (M4) and 1320 B (M7).
# Lowered (about 4 % above) after the tick's divisions moved to setParams: M4 / M7 .text
# 30872 / 33684 B, tick mean 2351 / 2684 and worst 2831 / 3338 instructions, painted stack
# 688 / 1200 B. The largest frames grew with the precomputed constants that setParams copies
# (1104 / 2064 B): those ceilings are unchanged.
# Both together (turn anticipation and the precomputed constants) measured M4 / M7: .text
# 31200 / 33620 B, tick mean 2357 / 2702 and worst 2864 / 3371 instructions, painted stack
# 776 / 1304 B; ceilings set about 4 % above. The largest frame, Mission::setParams (set-up
# time, not the tick: it holds a candidate copy of every stage's parameters and constants,
# now with the wheel-over and SMC constants), is 1128 / 2112 B: raised to 1180 / 2200 B.
# Feature sets (include/auvlos/features.hpp): the images fly Mission<T, 8, GncFeatures> (SMC
# heading over waypoints; no LQR design, depth hold or fields), whose core object is the
# min_core figures; core_* is now the full Mission (gnc_core_full.cpp). Mission::setParams no
# longer configures a copy of the Autopilot, nor Autopilot::setParams copies of its stages
# (each stage's setParams is all or nothing; only the LQR design can fail after validation,
# and it goes first), and the set-up functions are [[gnu::cold]] (compiled for size). Measured
# M4 / M7: min core .text 16277 / 17369 B, full core .text 31055 / 31893 B; the stack figures
# are now those of the images' core (largest frame LosGuidance::update, 368 / 656 B; before,
# Mission::setParams of the full core, 1128 / 2112 B). The images' tick no longer selects the
# heading law and vertical mode at run time: worst / mean 2679 / 2179 (M4), 3140 / 2479 (M7)
# instructions, painted stack 752 / 1296 B. Then the held paths (Mission::held,
# Autopilot::held) [[gnu::cold]] as well: min core .text 15981 / 17069 B, full core 30857 /
# 31635 B, tick worst / mean 2645 / 2148 (M4), 3141 / 2481 (M7), frame of Mission::update
# 16 / 24 B (it no longer inlines the held copy). Ceilings about 4 % above (frames: the next
# multiple of 8),
# but the M4 min core's at its goal, 16 KiB (4 % above would allow passing it) until both were merged.
# The tick's copies and repeated checks removed (the navigation check dead-reckons only when
# it feeds the dead-reckoned position, outputs built in place, one finiteness check of the
# sample for every stage, the legs' angles at setPath, allFinite by one sum): M4 / M7 tick
# mean 1468 / 1581 and worst 1898 / 2109 instructions, painted stack 556 / 960 B; those
# ceilings lowered to about 4 % above.
# Both together (feature sets and the tick's changes) measured M4 / M7: images' core .text
# 14759 / 16351 B, full core 29549 / 32041 B, tick worst / mean 1823 / 1415 and 1981 / 1480
# instructions, painted stack 556 / 944 B, largest frame (LosGuidance::updatePrechecked)
# 336 / 608 B, frame of Mission::update 16 / 24 B. Every ceiling set about 4 % above (frames:
# the next multiple of 8); the M4 images' core's is now below its 16 KiB goal.

# table_max_ulps: how far (in units in the last place of the target's scalar) any value of the
# target's table may lie from the host's ("target table matches the host table", fw_table_host
# --ulps; no absolute or relative floor). Measured and allowed: M4 float 0 (bit for bit on every
# column), M7 double 1 (the heading and pitch commands, the two columns that pass through libm's
# arctangents, whose last bit newlib and glibc need not round alike; every other column 0).

# Cortex-M4F, float core (goals: tick <= 2000 instructions, stack <= 1 KiB, min core .text <= 16 KiB)
set(AUVLOS_FW_CEILING_m4_min_core_text_bytes 15350)
set(AUVLOS_FW_CEILING_m4_min_core_data_bytes 0)
set(AUVLOS_FW_CEILING_m4_min_core_bss_bytes 0)
set(AUVLOS_FW_CEILING_m4_core_text_bytes 30730)
set(AUVLOS_FW_CEILING_m4_core_data_bytes 0)
set(AUVLOS_FW_CEILING_m4_core_bss_bytes 0)
set(AUVLOS_FW_CEILING_m4_stack_static_tick_frame_bytes 24)
set(AUVLOS_FW_CEILING_m4_stack_static_max_frame_bytes 352)
set(AUVLOS_FW_CEILING_m4_tick_stack_painted_bytes 580)
set(AUVLOS_FW_CEILING_m4_tick_instructions_max 1895)
set(AUVLOS_FW_CEILING_m4_tick_instructions_mean 1470)
set(AUVLOS_FW_CEILING_m4_table_max_ulps 0)
# Closed loop: three_wp flown through fw_fil_m4 (auvsim --firmware), measured 1478 / 1720.
set(AUVLOS_FW_CEILING_m4_fil_tick_instructions_mean 1540)
set(AUVLOS_FW_CEILING_m4_fil_tick_instructions_max 1790)
# ... through fw_fil_c_m4 (the C API: every feature, selected at run time), measured 1713 / 1960.
set(AUVLOS_FW_CEILING_m4_fil_c_tick_instructions_mean 1785)
set(AUVLOS_FW_CEILING_m4_fil_c_tick_instructions_max 2040)

# Cortex-M7, double core
set(AUVLOS_FW_CEILING_m7_min_core_text_bytes 17005)
set(AUVLOS_FW_CEILING_m7_min_core_data_bytes 0)
set(AUVLOS_FW_CEILING_m7_min_core_bss_bytes 0)
set(AUVLOS_FW_CEILING_m7_core_text_bytes 33325)
set(AUVLOS_FW_CEILING_m7_core_data_bytes 0)
set(AUVLOS_FW_CEILING_m7_core_bss_bytes 0)
set(AUVLOS_FW_CEILING_m7_stack_static_tick_frame_bytes 32)
set(AUVLOS_FW_CEILING_m7_stack_static_max_frame_bytes 640)
set(AUVLOS_FW_CEILING_m7_tick_stack_painted_bytes 985)
set(AUVLOS_FW_CEILING_m7_tick_instructions_max 2060)
set(AUVLOS_FW_CEILING_m7_tick_instructions_mean 1540)
set(AUVLOS_FW_CEILING_m7_table_max_ulps 1)
# Closed loop: three_wp flown through fw_fil_m7, measured 1682 / 2120.
set(AUVLOS_FW_CEILING_m7_fil_tick_instructions_mean 1750)
set(AUVLOS_FW_CEILING_m7_fil_tick_instructions_max 2205)
# ... through fw_fil_c_m7, measured 2281 / 2720.
set(AUVLOS_FW_CEILING_m7_fil_c_tick_instructions_mean 2375)
set(AUVLOS_FW_CEILING_m7_fil_c_tick_instructions_max 2830)
