#!/usr/bin/env bash
# Runs the property-based invariants (tests/test_properties.cpp) on many random models and prints
# the seeds that fail, with what is wrong; ctest runs seeds 1 to 200.
#   scripts/property_campaign.sh [FIRST] [COUNT] [BUILD_DIR]     (defaults: 1 5000 build)
set -euo pipefail
first=${1:-1}
count=${2:-5000}
build=${3:-build}
DROPGRID_PROPERTY_SEEDS="$first:$count" "$build/tests/test_properties" --gtest_filter=Properties.InvariantsHoldOnRandomModels \
  | grep -E '^seed |^  |seeds, ' || true
