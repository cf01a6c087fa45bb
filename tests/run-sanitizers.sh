#!/usr/bin/env bash
# The sanitizer and fuzzing job of .ci/run: builds the engine, the CLI and the core tests with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer (and libFuzzer coverage), runs the core tests, then
# runs every fuzz harness for DM_FUZZ_SECONDS (default 30) on its seed corpus; then builds the engine, the CLI
# and the threaded code's tests (dm_thread_tests) with ThreadSanitizer and runs them.
# Usage: tests/run-sanitizers.sh   (after .ci/install-deps.sh; DM_SAN_BUILD_DIR picks the build folder)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${DM_SAN_BUILD_DIR:-$root/build-san}
jobs=${DM_JOBS:-$(nproc)}
echo "== sanitizer build ($build): clang, ASan + UBSan, libFuzzer harnesses"
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDM_WERROR=ON \
  -DDM_SANITIZE=ON -DDM_BUILD_FUZZ=ON -DDM_BUILD_GUI=OFF -DDM_BUILD_BENCH=OFF -DDM_BUILD_TESTS=ON >/dev/null
cmake --build "$build" -j "$jobs"
echo "== core and CLI tests (labels core, cli) under ASan + UBSan"
# Left out here (they run uninstrumented in the main job): the statistical whole-pipeline studies
# (the 21-twin generation and batch, the 20-blow batch, the auto recovery table, the 48-blow recovery
# study of the pile models, 500 thesis-routine
# property cases, the doctor on its 19-record set and two CLI diagnoses) take about 30 CPU minutes under
# the sanitizers and repeat code paths that the other
# tests already drive (generator, matcher, CLI). So do the 10-record ramp generation, the byte-for-byte
# regeneration of the bundled data, the drift-correction study and the f60_mixed doctor run (about 3 CPU
# minutes instrumented); the threaded tests (Threads*) run under ThreadSanitizer below. Also left out: the
# regeneration of the demonstration site (72 blows matched, 8 minutes under ASan, its matcher path is the one
# above) and the RSA study and the CLI RSA sequence (minutes; RsaEmbedment and RsaBundledRecords drive the same code).
slow='CliSiteDemo\.BundledSite|RsaStudy\.|CliRsa\.ASequence|RecoveryStudy\.|ThesisTwinsCli\.|PileModels/ThesisTwinsBatch\.|CliMatch\.BatchOfTwentyRecords|MatchRecovery\.AutoRecovers|Property\.ThesisRoutine|DoctorRecovery\.|DoctorCancel\.|CliDiagnose\.(Writes|Screens)|CliEffect\.MatchWith|PrecompressionRampsCli\.|SynthCli\.SimulateReproduces|DriftCorrection\.AfterTheZeroLine|DoctorZeroLine\.|^Threads'
(cd "$build" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest -L '^(core|cli)$' -E "$slow" --output-on-failure -j "$jobs" --timeout 900)
echo "== fuzz smoke (${DM_FUZZ_SECONDS:-30} s per harness)"
tests/fuzz/run-fuzzers.sh "${DM_FUZZ_SECONDS:-30}" "$build"

# ThreadSanitizer: the code that runs on several threads (the doctor's screening, the optimizer's Jacobian
# columns and restarts, batch --jobs), through tests/core/ThreadsTest.cpp; only those targets are built.
# It reported the std::vector<bool> race of the doctor's screening (issue #17) when that code was put back.
tsan=${DM_TSAN_BUILD_DIR:-$root/build-tsan}
echo "== ThreadSanitizer build ($tsan)"
CC=clang CXX=clang++ cmake -S . -B "$tsan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDM_WERROR=ON -DDM_TSAN=ON \
  -DDM_BUILD_GUI=OFF -DDM_BUILD_BENCH=OFF -DDM_BUILD_TESTS=ON >/dev/null
cmake --build "$tsan" -j "$jobs" --target dm_thread_tests deltamatch-cli
echo "== threaded tests under ThreadSanitizer"
(cd "$tsan" && TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 ctest -L threads --output-on-failure --timeout 900)
