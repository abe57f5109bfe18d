#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan, build-fuzz/, -DVTI_FUZZ=ON,
# not part of the normal build) and runs each for SECONDS (default 60), seeded with the
# project's own files. Crashes land in build-fuzz/crashes/TARGET/; copy an input that found a
# defect to tests/data/fuzz/TARGET/ once it is fixed: the normal ctest replays it
# (tests/fuzz/test_fuzz_regressions.cpp).
#   tools/fuzz.sh [SECONDS] [TARGET...]     targets: scenario rail_profile wheel_profile
#                                           plain_profile slcs matrix_market dof_map
#                                           checkpoint_state
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(scenario rail_profile wheel_profile plain_profile slcs matrix_market dof_map
           checkpoint_state)
fi
build=build-fuzz
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DVTI_FUZZ=ON -DVTI_BUILD_TESTS=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" -j2 --target "${targets[@]/#/fuzz_}"

# Seeds: the project's files of each kind, and an exported model's Matrix Market and dofs.json.
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{scenario,rail_profile,wheel_profile,plain_profile,slcs,matrix_market,dof_map,checkpoint_state}
cp scenarios/*.yaml scenarios/vehicles/*.yaml "$seeds/scenario/"
find tests/data/profiles -name '*.prr' -exec cp {} "$seeds/rail_profile/" \;
cp tests/data/profiles/*.prw "$seeds/wheel_profile/"
# (Not `find | head`: with pipefail, find's SIGPIPE once head has its 20 would end the script.)
mapfile -t plain < <(find tests/data/profiles -name '*.txt' | sort)
cp "${plain[@]:0:20}" "$seeds/plain_profile/"
cp tests/data/profiles/*.slcs "$seeds/slcs/"
model_bin=build/bin/vtisim
if [ -x "$model_bin" ]; then
  # The tangent track (the embedded default is the turnout, which has no track.length_m).
  "$model_bin" model scenarios/tangent_track.yaml --set track.length_m=3 --export "$seeds/model" >/dev/null
  cp "$seeds"/model/*.mtx "$seeds/matrix_market/"
  cp "$seeds/model/dofs.json" "$seeds/dof_map/"
  # A checkpoint part of a short coupled run, without its 8-byte magic (the target reads the
  # records).
  "$model_bin" run scenarios/vehicle_tangent_fe.yaml --set end_time_s=0.0012 --quiet \
    --checkpoint-interval-s 0.001 --out "$seeds/ckpt_run" >/dev/null
  for f in "$seeds"/ckpt_run/checkpoint/*.bin; do tail -c +9 "$f" >"$seeds/checkpoint_state/$(basename "$f")"; done
fi
for t in "${targets[@]}"; do
  [ -d "tests/data/fuzz/$t" ] && find "tests/data/fuzz/$t" -type f ! -name README.md -exec cp {} "$seeds/$t/" \;
done

status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t" crashes="$build/crashes/$t"
  mkdir -p "$corpus" "$crashes"
  echo "fuzz: $t for $seconds s"
  # -rss_limit_mb: a reader that allocates what a size line asks for is a defect, not a run
  # to wait for; -max_len: the seeds are up to ~100 kB.
  # -timeout is wall time per input: a turnout scenario builds its layout and model in about
  # 3 s of CPU under ASan, 10 s of wall time on a loaded machine; the other readers take ms.
  timeout=10
  [ "$t" = scenario ] && timeout=60
  if ! ASAN_OPTIONS=detect_leaks=0 "$build/bin/fuzz_$t" -max_total_time="$seconds" \
      -rss_limit_mb=2048 -timeout="$timeout" -max_len=131072 -artifact_prefix="$crashes/" \
      -print_final_stats=1 "$corpus" "$seeds/$t" 2>"$build/fuzz_$t.log"; then
    status=1
    echo "fuzz: $t found a defect: $(ls "$crashes" | head -5) (log $build/fuzz_$t.log)"
  fi
  grep -E '^stat::(number_of_executed_units|peak_rss_mb)|^#[0-9]+.*DONE' "$build/fuzz_$t.log" || true
done
exit $status
