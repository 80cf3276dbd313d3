#!/usr/bin/env bash
# The development package from an installed prefix: `cmake --install --component development`
# of the already-built tree (nothing is rebuilt) puts the headers, the static libraries, the IDL
# and the CMake package under a fresh prefix; a small client found by find_package(mato) and
# linked with mato::wholebody (and mato::idl for a message type) configures, builds and runs.
# Usage: deploy_install_dev.sh <build dir>
set -euo pipefail
build=$1
prefix=$(mktemp -d)
trap '[ -n "${MATO_KEEP_PREFIX:-}" ] || rm -rf "$prefix"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" --component development >/dev/null
for f in include/mato/ocp/state.hpp include/mato/wholebody/wholebody.hpp include/mato/core/types.hpp include/mato/msg/plan.h \
         lib/libmato_wholebody.a lib/libmato_ocp.a lib/libmato_core.a lib/libmato_idl.a share/mato/idl/mato/msg/plan.idl \
         lib/cmake/mato/mato-config.cmake lib/cmake/mato/mato-config-version.cmake lib/cmake/mato/mato-targets.cmake; do
  [ -e "$prefix/$f" ] || fail "cmake --install --component development did not install $f"
done
# The development component is only that: no services, no units.
[ ! -e "$prefix/bin" ] || fail "the development component installed bin/: $(ls "$prefix/bin")"

client=$prefix/client
mkdir -p "$client"
cat >"$client/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(mato_client LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(mato 0.1 REQUIRED)
add_executable(app main.cpp)
target_link_libraries(app mato::wholebody mato::idl)
CMAKE
cat >"$client/main.cpp" <<'CPP'
// x (+) (x1 (-) x0) on R^3 from libmato_ocp (linked through mato::wholebody), and a message
// type from the IDL.
#include <cstdio>

#include "mato/msg/plan.h"
#include "mato/ocp/state.hpp"

int main() {
  const mato::ocp::VectorState state(3);
  const Eigen::Vector3d x0(1.0, 2.0, 3.0), x1(1.5, 2.0, 2.0);
  const Eigen::VectorXd dx = state.difference(x0, x1);
  const Eigen::VectorXd back = state.integrate(x0, dx);
  mato_msg_PlanStatus status{};
  status.plan_id = 24;
  std::printf("dx %.1f %.1f %.1f, back %.1f, plan %llu\n", dx[0], dx[1], dx[2], back[2],
              static_cast<unsigned long long>(status.plan_id));
  return (back - x1).norm() < 1e-12 ? 0 : 1;
}
CPP
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$client" -B "$client/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  >"$client/configure.log" 2>&1 || fail "find_package(mato) from $prefix: $(tail -20 "$client/configure.log")"
cmake --build "$client/build" >"$client/build.log" 2>&1 || fail "the client did not build: $(tail -30 "$client/build.log")"
out=$("$client/build/app") || fail "the client ran but failed: $out"
[ "$out" = "dx 0.5 0.0 -1.0, back 2.0, plan 24" ] || fail "the client printed '$out'"
echo "client built against $prefix: $out"
