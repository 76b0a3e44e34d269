#!/usr/bin/env bash
# scripts/check-layering on tiny fake trees (never the real one, whose state changes): a clean
# tree passes; a forbidden include, a non-Params header in io, a Params header with a heavy
# include, an unknown module, a cycle (allowed by a temporary rules file) and an include that
# resolves to nothing are each reported with their file:line and exit status 1.
# Usage: test_layering.sh [path/to/check-layering]   (default: ../../scripts/check-layering)
set -uo pipefail
checker=${1:-"$(cd "$(dirname "$0")/../.." && pwd)/scripts/check-layering"}
rules="$(dirname "$checker")/layering.rules"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# put <path> <line>...: writes the file (lines as given) into the current fake tree.
put() {
  local path=$tree/$1
  shift
  mkdir -p "$(dirname "$path")"
  printf '%s\n' "$@" >"$path"
}

# new_tree <name>: a clean tree with the real rules; sets $tree.
new_tree() {
  tree=$tmp/$1
  mkdir -p "$tree/scripts"
  cp "$rules" "$tree/scripts/layering.rules"
  put src/core/a.hpp '#pragma once' '#include <vector>'
  put src/geometry/b.hpp '#pragma once' '#include "core/a.hpp"' '#include "detail/d.hpp"'
  put src/geometry/detail/d.hpp '#pragma once' '#include "core/a.hpp"'
  put src/aero/c.cpp '#include "geometry/b.hpp"' '#include "core/a.hpp"'
  put src/aero/params.hpp '#pragma once' '#include "geometry/b.hpp"'
  put src/beam/params.hpp '#pragma once' '#include "core/a.hpp"'
  put src/coupling/params.hpp '#pragma once' '#include "beam/params.hpp"' \
    '#include "aero/params.hpp"'
  put src/io/config.hpp '#pragma once' '#include "aero/params.hpp"' '#include "beam/params.hpp"'
  put tools/common/cli_main.hpp '#pragma once' '#include "core/a.hpp"'
  put tools/vawt-x/main.cpp '#include "cli_main.hpp"' '#include "io/config.hpp"'
}

# run_check: runs the checker on $tree; sets $out and $rc.
run_check() {
  out=$("$checker" --root "$tree" 2>&1)
  rc=$?
}

expect_rc() {
  [ "$rc" = "$1" ] || fail "$2: exit status $rc, expected $1; output:"$'\n'"$out"
}

expect_line() {  # expect_line <case> <regex>: some output line matches
  grep -Eq -- "$2" <<<"$out" || fail "$1: no line matching '$2' in:"$'\n'"$out"
}

# (a) a clean tree passes with a summary; --quiet prints nothing
new_tree clean
run_check
expect_rc 0 "clean tree"
expect_line "clean tree" '^check-layering: 10 files, [0-9]+ includes checked'
quiet=$("$checker" --root "$tree" --quiet 2>&1)
[ -z "$quiet" ] || fail "clean tree --quiet printed: $quiet"

# (b) forbidden includes
new_tree violations
put src/beam/beam_model.hpp '#pragma once' '#include "core/a.hpp"'
put src/core/a.hpp '#pragma once' '' '#include "beam/beam_model.hpp"'
put src/aero/vortex_model.hpp '#pragma once' '#include "aero/params.hpp"'
put src/io/reader.cpp '#include "io/config.hpp"' '#include "aero/vortex_model.hpp"'
put src/beam/params.hpp '#pragma once' '#include "beam/beam_model.hpp"'
put src/app/study.cpp '#include "core/a.hpp"'
run_check
expect_rc 1 "violations"
expect_line "core -> beam" \
  '^src/core/a.hpp:3: core may not include "beam/beam_model.hpp" \(core may include: nothing\)$'
expect_line "io -> non-Params aero" \
  '^src/io/reader.cpp:2: io may not include "aero/vortex_model.hpp" \(io may include: core geometry'
expect_line "Params header" \
  '^src/beam/params.hpp:2: Params header beam/params.hpp may not include "beam/beam_model.hpp"'
expect_line "unknown module" "^src/app: unknown module 'app'"
expect_line "core <-> beam cycle" '^cycle: beam -> core -> beam'
if grep -q 'may not include "io/config.hpp"' <<<"$out"; then
  fail "violations: an include of the module itself reported"
fi

# (c) a cycle between two modules that the rules allow both ways
new_tree cycle
cat >"$tree/scripts/layering.rules" <<'EOF'
# temporary rules: alpha and beta may include each other
core:
alpha: core beta
beta:  core alpha
EOF
rm -rf "$tree/src" "$tree/tools"
put src/core/a.hpp '#pragma once'
put src/alpha/x.hpp '#pragma once' '#include "core/a.hpp"' '#include "beta/y.hpp"'
put src/beta/y.cpp '#include "alpha/x.hpp"'
put src/beta/y.hpp '#pragma once'
run_check
expect_rc 1 "cycle"
expect_line "cycle" '^cycle: alpha -> beta -> alpha$'
expect_line "cycle edge alpha -> beta" '^  src/alpha/x.hpp:3: alpha -> beta$'
expect_line "cycle edge beta -> alpha" '^  src/beta/y.cpp:1: beta -> alpha$'
if grep -q 'may not include' <<<"$out"; then fail "cycle: an allowed include reported"; fi

# (d) an include that resolves to nothing
new_tree unresolved
put src/aero/c.cpp '#include "geometry/b.hpp"' '#include "nowhere/missing.hpp"'
run_check
expect_rc 1 "unresolved"
expect_line "unresolved" '^src/aero/c.cpp:2: "nowhere/missing.hpp" resolves to no file'

# (e) a library that belongs to another module: only io reads YAML, only the tools parse flags
new_tree library
put src/aero/c.cpp '#include "geometry/b.hpp"' '#include <yaml-cpp/yaml.h>'
put src/io/config.hpp '#pragma once' '#include <yaml-cpp/yaml.h>'
run_check
expect_rc 1 "library"
expect_line "library" '^src/aero/c.cpp:2: aero may not include <yaml-cpp/yaml.h> \(only io may use yaml-cpp/\)'
if grep -q '^src/io/config.hpp' <<<"$out"; then fail "library: io's own yaml-cpp include reported"; fi

if [ "$failures" -ne 0 ]; then
  echo "test_layering: $failures failure(s)"
  exit 1
fi
echo "test_layering: all checks passed (clean tree, violations, cycle, unresolved include, library)"
