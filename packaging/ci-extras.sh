#!/usr/bin/env bash
# The checks CI is to run after the README's second command (issue 17), not in .ci/run yet:
#   - the package check (packaging/check-install.sh: lintian, an install into a clean bookworm
#     root with tvm and tvm-studio run there), in the background: it is mostly downloading
#     and unpacking, so it overlaps the sanitizer build's compiling;
#   - the pipeline and CLI tests under AddressSanitizer + UndefinedBehaviorSanitizer (the asan
#     preset builds only those, tvm and the fuzz targets), then every fuzz target for a fixed
#     number of inputs (fuzz/run-fuzzers.sh).
# Needs the release build and `packaging/install-deps.sh --tests`.
set -euo pipefail
cd "$(dirname "$0")/.."

mkdir -p build/ci
started=$SECONDS
packaging/check-install.sh >build/ci/check-install.log 2>&1 &
package_check=$!

sanitizers=0
{ cmake --preset asan && cmake --build --preset asan && ctest --preset asan &&
    fuzz/run-fuzzers.sh build/asan 2000; } || sanitizers=$?

package=0
wait "$package_check" || package=$?
cat build/ci/check-install.log
echo "ci-extras: sanitizers and fuzzing exit $sanitizers, package check exit $package" \
  "($((SECONDS - started)) s)"
[ "$sanitizers" -eq 0 ] && [ "$package" -eq 0 ]
