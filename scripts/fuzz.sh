#!/usr/bin/env bash
# Fuzzes the model reader with libFuzzer for MINUTES minutes (default 10):
#   bash scripts/fuzz.sh [MINUTES] [--update-corpus]
# Builds tests/fuzz/model_reader_target.cpp with clang, AddressSanitizer, UBSan and libFuzzer in
# build-fuzz/ (installs clang, libFuzzer and libomp from Debian when they are missing), seeds it
# with tests/fuzz/corpus, tests/fuzz/found, tests/cli and the examples, and runs it with the
# model format's dictionary (tests/fuzz/model.dict). Inputs that crash it land in
# build-fuzz/artifacts/: copy each into tests/fuzz/found/ under a name that says what it does,
# fix it, and ctest's fuzz.replay keeps it fixed. --update-corpus merges what the run learned
# into tests/fuzz/corpus (the smallest set with the same coverage), to be committed.
set -euo pipefail

minutes=10
update=0
for a in "$@"; do
  case "$a" in
    --update-corpus) update=1 ;;
    *[!0-9]* | '') echo "usage: bash scripts/fuzz.sh [MINUTES] [--update-corpus]" >&2; exit 2 ;;
    *) minutes=$a ;;
  esac
done

root=$(cd "$(dirname "$0")/.." && pwd)
build=${DROPGRID_FUZZ_BUILD:-$root/build-fuzz}

bash "$root/scripts/install_missing.sh" fuzz clang libclang-rt-14-dev libomp-dev

flags="-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDROPGRID_FUZZ=ON \
  -DDROPGRID_BUILD_TESTS=OFF -DDROPGRID_BUILD_BENCHMARKS=OFF -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" > /dev/null
cmake --build "$build" --target fuzz_model_reader -j2

mkdir -p "$build/corpus" "$build/seeds" "$build/artifacts"
cp "$root"/examples/*/*.yaml "$root"/tests/cli/*.yaml "$build/seeds/"
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
"$build/tests/fuzz/fuzz_model_reader" "$build/corpus" "$build/seeds" "$root/tests/fuzz/corpus" "$root/tests/fuzz/found" \
  -dict="$root/tests/fuzz/model.dict" -max_total_time=$((minutes * 60)) -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$build/artifacts/" -print_final_stats=1

if [ "$update" = 1 ]; then
  "$build/tests/fuzz/fuzz_model_reader" -merge=1 "$root/tests/fuzz/corpus" "$build/corpus" -max_len=65536
  echo "fuzz: tests/fuzz/corpus updated ($(ls "$root/tests/fuzz/corpus" | wc -l) inputs)"
fi
echo "fuzz: no crash in $minutes minutes (artifacts, if any, in $build/artifacts/)"
