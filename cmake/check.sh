#!/usr/bin/env bash
# Every check auvlos has, in order; the README's test command and the body of CI.
#
# Usage: bash cmake/check.sh [STAGE...]      default: all stages, in this order
#   release   release build, warnings as errors, every test (the Python module's pytest suites too)
#   asan      clang build with AddressSanitizer + UndefinedBehaviorSanitizer, every test
#             (but the Python module's: an instrumented extension would need the sanitizer
#             runtime preloaded into the interpreter)
#   firmware  Cortex-M cross builds and their checks
#   static    clang-tidy and cppcheck over auvlos's own code
#   fuzz      short runs of the fuzz targets
#
# Installs the missing Debian packages first (cmake/deps.sh all), stops at the first stage
# that fails, and ends with one line `check: N passed, M failed, K skipped` that adds up the
# tests of all stages, counted one by one from ctest's result lines (ctest's own "passed"
# counts a skipped test as passed). A skipped test fails the stage when every package of
# cmake/deps.sh is installed: then nothing it needs is missing, so it should have run.
# Build trees go to $AUVLOS_BUILD_ROOT/<preset> (default build/).
# Set AUVLOS_SKIP_DEPS=1 to skip the package step, AUVLOS_JOBS to change -j2.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
BUILD_ROOT=${AUVLOS_BUILD_ROOT:-build}
JOBS=${AUVLOS_JOBS:-2}
ALL_STAGES=(release asan firmware static fuzz)

TOTAL_PASSED=0
TOTAL_FAILED=0
TOTAL_SKIPPED=0
CURRENT_STAGE=""
MISSING_PACKAGES=""  # of cmake/deps.sh all, known after the package step

say() { printf 'check: %s\n' "$*"; }
totals() { printf 'check: %d passed, %d failed, %d skipped\n' "$TOTAL_PASSED" "$1" "$TOTAL_SKIPPED"; }
fail() {
  say "FAILED in stage '${CURRENT_STAGE}': $*" >&2
  totals "$((TOTAL_FAILED > 0 ? TOTAL_FAILED : 1))"
  exit 1
}

# configure PRESET [cmake args...]: configure the preset into $BUILD_ROOT/PRESET.
configure() {
  local preset=$1
  shift
  cmake --preset "$preset" -B "$BUILD_ROOT/$preset" "$@" >"$BUILD_ROOT/$preset.configure.log" 2>&1 ||
    { cat "$BUILD_ROOT/$preset.configure.log"; fail "cmake configure of preset $preset"; }
  say "configured $preset into $BUILD_ROOT/$preset"
}

build() {
  cmake --build "$BUILD_ROOT/$1" -j"$JOBS" || fail "build of $BUILD_ROOT/$1"
}

# run_ctest DIR: run every test, show the failures and skips, add its counts to the totals.
# Each test is counted by its own result line: Passed, ***Skipped or ***Not Run (Disabled),
# anything else (***Failed, ***Timeout, ***Exception, ***Not Run) failed; the sum must be
# the total of ctest's summary line.
run_ctest() {
  local dir=$1 log
  log="$BUILD_ROOT/$(basename "$dir").ctest.log"
  local rc=0
  ctest --test-dir "$dir" -j"$JOBS" --output-on-failure --no-tests=error >"$log" 2>&1 || rc=$?
  # Failures and their output in full; the passing tests only as a count.
  grep -v -E '^ *(Start +[0-9]+: |[0-9]+/[0-9]+ Test +#[0-9]+: .* +Passed +)' "$log" || true
  local results='^ *[0-9]+/[0-9]+ Test +#[0-9]+: '
  local line total passed skipped failed
  line=$(grep -E '[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -n 1 || true)
  if [ -z "$line" ]; then
    fail "ctest in $dir printed no result line (exit $rc)"
  fi
  total=$(sed -E 's/.* failed out of ([0-9]+).*/\1/' <<<"$line")
  passed=$(grep -c -E "$results.* +Passed +[0-9.]+ sec" "$log" || true)
  skipped=$(grep -c -E "$results.*\*\*\*(Skipped|Not Run \(Disabled\)) " "$log" || true)
  failed=$(($(grep -c -E "$results" "$log" || true) - passed - skipped))
  TOTAL_PASSED=$((TOTAL_PASSED + passed))
  TOTAL_FAILED=$((TOTAL_FAILED + failed))
  TOTAL_SKIPPED=$((TOTAL_SKIPPED + skipped))
  say "ctest $dir: $passed passed, $failed failed, $skipped skipped"
  if [ "$rc" -ne 0 ] || [ "$failed" -ne 0 ]; then
    fail "$failed of $total tests failed in $dir (ctest exit $rc)"
  fi
  # ctest's total holds the skipped tests but not the disabled ones.
  local disabled
  disabled=$(grep -c -E "$results.*\*\*\*Not Run \(Disabled\) " "$log" || true)
  if [ $((passed + skipped - disabled)) -ne "$total" ]; then
    fail "ctest in $dir: $passed passed and $((skipped - disabled)) skipped do not add up to its $total tests"
  fi
  if [ "$total" -eq 0 ]; then
    fail "no tests ran in $dir"
  fi
  if [ "$skipped" -ne 0 ]; then
    grep -E "$results.*\*\*\*(Skipped|Not Run \(Disabled\)) " "$log" | sed -E 's/^ *[0-9]+\/[0-9]+ Test +#[0-9]+: /check: skipped: /; s/ \.+\*\*\*.*//'
    if [ -z "$MISSING_PACKAGES" ]; then
      fail "$skipped tests skipped in $dir although every package of cmake/deps.sh is installed (their output: $log)"
    fi
    say "skipped: allowed, packages of cmake/deps.sh are missing: $MISSING_PACKAGES"
  fi
}

# --- stages ----------------------------------------------------------------------------------

stage_release() {
  configure release -DAUVLOS_WERROR=ON
  build release
  run_ctest "$BUILD_ROOT/release"
  # The Python module (python/, docs/python.md): built wherever pybind11 is installed, and its
  # pytest suites among the tests above.
  if compgen -G "$BUILD_ROOT/release/python/site/auvlos*.so" >/dev/null; then
    say "python module: built; $(grep -c -E 'Test +#[0-9]+: python_.* Passed' "$BUILD_ROOT/release.ctest.log") pytest suites passed"
  elif dpkg-query -W -f='${Status}' pybind11-dev 2>/dev/null | grep -q "install ok installed"; then
    fail "pybind11 is installed but the Python module was not built (see $BUILD_ROOT/release.configure.log)"
  else
    say "python module: skipped (no pybind11: cmake/deps.sh python)"
  fi
  # Benchmark smoke run: auvbench still builds and runs (figures are not checked).
  if [ -x "$BUILD_ROOT/release/apps/bench/auvbench" ]; then
    "$BUILD_ROOT/release/apps/bench/auvbench" --benchmark_min_time=0.01 >"$BUILD_ROOT/bench-smoke.log" 2>&1 ||
      { cat "$BUILD_ROOT/bench-smoke.log"; fail "benchmark smoke run"; }
    say "benchmark smoke run: ok (log: $BUILD_ROOT/bench-smoke.log)"
  fi
}

stage_asan() {
  configure asan -DAUVLOS_WERROR=ON
  build asan
  # halt at the first report; leaks count as failures.
  ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1" \
  UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    run_ctest "$BUILD_ROOT/asan"
}

# Each Cortex-M preset: cross build (warnings as errors), then its ctest checks (symbols of
# the linked images, QEMU runs, host-vs-target table, size and stack ceilings, the
# firmware-in-the-loop missions flown by auvsim).
stage_firmware() {
  if [ ! -d cmake/toolchains ]; then
    say "no firmware toolchains (cmake/toolchains/): skipped"
    return 0
  fi
  local preset host_table=(-DAUVLOS_FW_HOST_TABLE= -DAUVLOS_FW_HOST_AUVSIM=)
  # The host side of the host-vs-target table and auvsim for the firmware-in-the-loop tests: the
  # release tree's programs, brought up to date, instead of a sub-build per target.
  if [ -f "$BUILD_ROOT/release/CMakeCache.txt" ] &&
     cmake --build "$BUILD_ROOT/release" -j"$JOBS" --target fw_table_host auvsim >/dev/null 2>&1; then
    local release
    release=$(cd "$BUILD_ROOT/release" && pwd)
    host_table=(-DAUVLOS_FW_HOST_TABLE="$release/apps/firmware/host/fw_table_host"
                -DAUVLOS_FW_HOST_AUVSIM="$release/apps/auvsim/auvsim")
  fi
  for preset in fw-m4 fw-m7; do
    configure "$preset" "${host_table[@]}"
    build "$preset"
    run_ctest "$BUILD_ROOT/$preset"
  done
  # The docs' firmware tables are those figures (cmake/figures.py writes them; here it checks).
  python3 cmake/figures.py --check --build-root "$BUILD_ROOT" ||
    fail "the firmware figure tables of README.md / apps/firmware/README.md are stale: python3 cmake/figures.py"
}

# clang-tidy over the release build's own translation units (library, simulator, apps; every
# public header once, see cmake/tidy_db.py), then cppcheck over the whole tree.
stage_static() {
  [ -f "$BUILD_ROOT/release/compile_commands.json" ] || configure release -DAUVLOS_WERROR=ON
  local tidy_log="$BUILD_ROOT/clang-tidy.log"
  say "clang-tidy ($(clang-tidy --version | grep -o 'version [0-9.]*'), checks from .clang-tidy)"
  local tidy_rc=0 t_tidy=$SECONDS
  local runner
  runner=$(command -v run-clang-tidy-14 || command -v run-clang-tidy) ||
    fail "run-clang-tidy not found (Debian package clang-tidy)"
  python3 cmake/tidy_db.py . "$BUILD_ROOT/release" "$BUILD_ROOT/tidy" || fail "cmake/tidy_db.py"
  "$runner" -quiet -p "$BUILD_ROOT/tidy" -j "$JOBS" \
    -extra-arg=-Wno-unknown-warning-option >"$tidy_log" 2>&1 || tidy_rc=$?
  if [ "$tidy_rc" -ne 0 ] || grep -q -E '(warning|error): ' "$tidy_log"; then
    grep -v -E '^(clang-tidy|[0-9]+ warnings? generated|Suppressed [0-9]+ warnings|Use -header-filter|Running clang-tidy|Enabled checks)' "$tidy_log" || true
    fail "clang-tidy found problems (full log: $tidy_log)"
  fi
  say "clang-tidy: clean ($((SECONDS - t_tidy)) s)"

  say "cppcheck ($(cppcheck --version))"
  local t_cppcheck=$SECONDS
  local dirs=()
  for d in include src apps tests docs/examples; do [ -d "$d" ] && dirs+=("$d"); done
  cppcheck --quiet --error-exitcode=1 --inline-suppr -j "$JOBS" \
    --std=c++17 --enable=warning,performance,portability \
    --suppress=missingIncludeSystem --suppressions-list=cmake/cppcheck-suppressions.txt \
    -I include -I tests \
    --cppcheck-build-dir="$(mkdir -p "$BUILD_ROOT/cppcheck" && echo "$BUILD_ROOT/cppcheck")" \
    "${dirs[@]}" || fail "cppcheck found problems"
  say "cppcheck: clean ($((SECONDS - t_cppcheck)) s)"
}

# Each libFuzzer target (tests/fuzz, docs/fuzzing.md), built in the sanitizer tree (the asan
# preset is clang with ASan and UBSan and builds the fuzzers too, so after the asan stage this
# builds nothing), fuzzed on a copy of its seed corpus in the build tree (the repository's
# corpus is never written); any crash, sanitizer report or invariant trap fails. The targets
# run side by side (libFuzzer uses one core each).
# By default each target tries a fixed number of inputs (about 15 s each here) from a fixed
# seed (AUVLOS_FUZZ_SEED, default 1): the stage's length does not depend on the machine, and
# the mutations start the same way every time (libFuzzer's corpus scheduling also weighs
# execution times, so two runs still try somewhat different inputs; a red stage is a real
# finding, with its reproducer in the artifacts folder it names). AUVLOS_FUZZ_SECONDS=N fuzzes
# each target for N seconds instead, with a random seed unless AUVLOS_FUZZ_SEED is set.
# The corpus replays themselves run under ctest in the release and asan stages.
stage_fuzz() {
  if [ ! -f tests/fuzz/CMakeLists.txt ]; then
    say "no fuzz targets (tests/fuzz/): skipped"
    return 0
  fi
  command -v clang++ >/dev/null || fail "clang++ not found (Debian packages clang, libclang-rt-14-dev)"
  # target:inputs of the repeatable run
  local plan=(fuzz_scenario_loader:60000 fuzz_guidance_tick:8000 fuzz_field_planner:10000 fuzz_navlog_reader:30000
              fuzz_command_line:20000)
  local dir="$BUILD_ROOT/asan"
  [ -f "$dir/CMakeCache.txt" ] || configure asan -DAUVLOS_WERROR=ON
  local targets=("${plan[@]%%:*}")
  cmake --build "$dir" -j"$JOBS" --target "${targets[@]}" || fail "build of the fuzz targets"
  local entry t runs work mode_args pids=()
  for entry in "${plan[@]}"; do
    t=${entry%%:*}
    runs=${entry##*:}
    work="$dir/fuzz-run/$t"
    rm -rf "$work"
    mkdir -p "$work/corpus" "$work/artifacts"
    cp tests/fuzz/corpus/"$t"/* "$work/corpus/"
    if [ -n "${AUVLOS_FUZZ_SECONDS:-}" ]; then
      mode_args=(-max_total_time="$AUVLOS_FUZZ_SECONDS" -seed="${AUVLOS_FUZZ_SEED:-0}")
    else
      mode_args=(-runs="$runs" -seed="${AUVLOS_FUZZ_SEED:-1}" -max_total_time=300)
    fi
    "$dir/tests/fuzz/$t" "${mode_args[@]}" -rss_limit_mb=2048 -timeout=25 -print_final_stats=1 \
      -artifact_prefix="$work/artifacts/" "$work/corpus" >"$work/fuzz.log" 2>&1 &
    pids+=($!)
  done
  local k rc failed=""
  for k in "${!targets[@]}"; do
    t=${targets[$k]}
    work="$dir/fuzz-run/$t"
    rc=0
    wait "${pids[$k]}" || rc=$?
    if [ "$rc" -ne 0 ]; then
      grep -E -A30 'ERROR|invariant|finding|runtime error' "$work/fuzz.log" | head -n 60 || tail -n 40 "$work/fuzz.log"
      say "$t: exit $rc after fuzzing (log: $work/fuzz.log, reproducer in $work/artifacts/)"
      failed+=" $t"
      continue
    fi
    say "$t: $(grep -o 'Done [0-9]* runs in [0-9]* second' "$work/fuzz.log" | tail -n 1 | sed 's/Done //; s/ second/ s/')," \
        "$(grep -E '^#[0-9]+.*(DONE|cov:)' "$work/fuzz.log" | tail -n 1 | grep -o 'cov: [0-9]*' || echo 'cov: ?'), no crash"
  done
  [ -z "$failed" ] || fail "fuzzing found problems in:$failed"
}

# --- main ------------------------------------------------------------------------------------

stages=("$@")
[ ${#stages[@]} -eq 0 ] && stages=("${ALL_STAGES[@]}")
for s in "${stages[@]}"; do
  if ! declare -F "stage_$s" >/dev/null; then
    echo "check.sh: unknown stage '$s' (stages: ${ALL_STAGES[*]})" >&2
    exit 2
  fi
done

if [ "${AUVLOS_SKIP_DEPS:-0}" != 1 ]; then
  CURRENT_STAGE=deps
  bash cmake/deps.sh all || fail "installing the Debian packages (cmake/deps.sh all)"
fi
MISSING_PACKAGES=$(bash cmake/deps.sh --missing all)
mkdir -p "$BUILD_ROOT"

START=$SECONDS
for s in "${stages[@]}"; do
  CURRENT_STAGE=$s
  say "=== stage $s ==="
  t0=$SECONDS
  "stage_$s"
  say "=== stage $s done in $((SECONDS - t0)) s ==="
done
say "all stages (${stages[*]}) passed in $((SECONDS - START)) s"
totals "$TOTAL_FAILED"
