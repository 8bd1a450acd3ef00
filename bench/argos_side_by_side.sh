#!/usr/bin/env bash
# Times ARGoS 3 beside swarmplan on the same swarm sizes and simulated times (docs/PERFORMANCE.md,
# "Against ARGoS 3"). We do not ship ARGoS: this script clones and builds it, its examples and
# CPFA-ARGoS in a scratch directory (Release, no Qt visualisation, single thread), then runs
#   ARGoS foraging (argos3-examples, 20 foot-bots, 600 s)  vs  swarmplan random-walk, 20 rovers, 10 min
#   CPFA-ARGoS, 6 and 30 robots, 3,600 s                    vs  swarmplan cpfa, 6 and 30 rovers, 60 min
# three times each, and prints wall and user times (medians) with the load average.
# Needs (Debian): liblua5.3-dev libfreeimage-dev libfreeimageplus-dev cmake g++ git; not in
# scripts/install-deps, since the project does not use them.
# Usage: bench/argos_side_by_side.sh [SCRATCH_DIR] [JOBS]
#   ARGOS_GIT, ARGOS_EXAMPLES_GIT, CPFA_GIT: where to clone from (default: GitHub).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
W=${1:-/tmp/argos}
JOBS=${2:-1}
SP=${SWARMPLAN:-$ROOT/build/apps/swarmplan}
[ -x "$SP" ] || { echo "argos_side_by_side: build swarmplan first (./scripts/build)" >&2; exit 2; }
mkdir -p "$W"
cd "$W"
clone() { [ -d "$2" ] || git clone -q "$1" "$2"; }
clone "${ARGOS_GIT:-https://github.com/ilpincy/argos3.git}" argos3
clone "${ARGOS_EXAMPLES_GIT:-https://github.com/ilpincy/argos3-examples.git}" argos3-examples
clone "${CPFA_GIT:-https://github.com/BCLab-UNM/CPFA-ARGoS.git}" CPFA-ARGoS
PREFIX=$W/install
if [ ! -x "$PREFIX/bin/argos3" ]; then
  mkdir -p argos3/build_simulator
  (cd argos3/build_simulator &&
    cmake -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$PREFIX" -DARGOS_BUILD_FOR=simulator \
      -DARGOS_DOCUMENTATION=OFF -DARGOS_FORCE_NO_QTOPENGL=ON -DARGOS_INSTALL_LDSOCONF=OFF \
      -DARGOS_BUILD_NATIVE=OFF ../src >cmake.log &&
    make -j"$JOBS" >make.log && make install >install.log)
fi
export PATH=$PREFIX/bin:$PATH LD_LIBRARY_PATH=$PREFIX/lib/argos3:${LD_LIBRARY_PATH:-}
export ARGOS_PLUGIN_PATH=$PREFIX/lib/argos3 CMAKE_PREFIX_PATH=$PREFIX
ARGOS_CMAKE=$PREFIX/share/argos3/cmake
if [ ! -d argos3-examples/build ]; then
  mkdir -p argos3-examples/build
  (cd argos3-examples/build && cmake -DCMAKE_BUILD_TYPE=Release -DARGOS_CMAKE_DIR="$ARGOS_CMAKE" \
    -DARGOS_FORCE_NO_QTOPENGL=ON .. >cmake.log && make -j"$JOBS" >make.log)
fi
if [ ! -d CPFA-ARGoS/build ]; then
  # CPFA-ARGoS (2019) looks for ARGoS through a pkg-config file and Lua 5.2, which current ARGoS
  # and Debian 12 do not have: its top-level CMakeLists.txt is edited to find them as they are.
  python3 - CPFA-ARGoS/CMakeLists.txt <<'PY'
import re, sys
p = sys.argv[1]; s = open(p).read()
s = re.sub(r'if \(NOT APPLE\)\s*set\(CMAKE_CXX_FLAGS "-std=c\+\+0x"\)\s*endif\(\)', 'set(CMAKE_CXX_STANDARD 17)', s)
s = re.sub(r'find_package\(PkgConfig\)\s*pkg_check_modules\(ARGOS REQUIRED argos3_simulator\)\s*'
           r'set\(CMAKE_MODULE_PATH \$\{CMAKE_MODULE_PATH\} \$\{ARGOS_PREFIX\}/share/argos3/cmake\)',
           'find_package(ARGoS REQUIRED)', s, count=1)
s = re.sub(r'# Check for required libraries[^\n]*\n\s*include\(ARGoSCheckQTOpenGL\)\s*', '', s)
s = re.sub(r'# Find the ARGoS package\s*find_package\(PkgConfig\)\s*pkg_check_modules\(ARGOS REQUIRED argos3_simulator\)\s*'
           r'set\(CMAKE_MODULE_PATH \$\{CMAKE_MODULE_PATH\} \$\{ARGOS_PREFIX\}/share/argos3/cmake\)\s*', '', s)
s = s.replace('find_package(Lua52 REQUIRED)', 'find_package(Lua REQUIRED)')
s = s.replace('${ARGOS_LIBRARY_DIRS}', '${ARGOS_LIBRARY_DIR}')
open(p, 'w').write(s)
PY
  mkdir -p CPFA-ARGoS/build
  (cd CPFA-ARGoS/build && cmake -DCMAKE_BUILD_TYPE=Release -DARGOS_CMAKE_DIR="$ARGOS_CMAKE" \
    -DARGOS_FORCE_NO_QTOPENGL=ON -DBUILD_EVOLVER=NO .. >cmake.log && make -j"$JOBS" >make.log)
fi
# The experiments: foraging for 600 s without its <visualization> block (20 foot-bots and one
# thread are its defaults); CPFA's example (6 robots, 3,600 s, one thread) and a 30-robot copy.
python3 - argos3-examples/experiments/foraging.argos argos3-examples/experiments/foraging_600.argos <<'PY'
import re, sys
s = open(sys.argv[1]).read()
s = re.sub(r'length="0"', 'length="600"', s, count=1)
s = re.sub(r'<visualization>.*?</visualization>', '<visualization />', s, flags=re.S)
open(sys.argv[2], 'w').write(s)
PY
sed 's/quantity="6"/quantity="30"/; s/layout="2, 3, 1"/layout="5, 6, 1"/' \
  CPFA-ARGoS/experiments/CPFAExample.xml >CPFA-ARGoS/experiments/CPFA_30.xml
R=$W/runs
mkdir -p "$R"
median() { sort -n | sed -n 2p; }
timeit() {  # timeit NAME DIR COMMAND...: three runs; prints the medians
  local name=$1 dir=$2
  shift 2
  local load
  load=$(uptime | sed 's/.*load average: //')
  for i in 1 2 3; do
    (cd "$dir" && /usr/bin/time -f "%e %U" -o "$R/$name.$i" "$@" >"$R/$name.$i.out" 2>&1)
  done
  printf '| %s | %s s | %s s | %s |\n' "$name" "$(cat "$R/$name".[123] | awk '{print $1}' | median)" \
    "$(cat "$R/$name".[123] | awk '{print $2}' | median)" "$load"
}
echo "| run | wall (median of 3) | user (median of 3) | load average at start |"
echo "|---|---|---|---|"
timeit argos-foraging-20-600s argos3-examples argos3 -n -c experiments/foraging_600.argos
timeit argos-cpfa-6-3600s CPFA-ARGoS argos3 -n -c experiments/CPFAExample.xml
timeit argos-cpfa-30-3600s CPFA-ARGoS argos3 -n -c experiments/CPFA_30.xml
timeit swarmplan-random-walk-20-10min "$W" "$SP" sim --scenario swarmathon-final --strategy random-walk \
  --rovers 20 --minutes 10 --seed 1 --out "$W/sp20"
timeit swarmplan-cpfa-6-60min "$W" "$SP" sim --scenario swarmathon-final --strategy cpfa --rovers 6 \
  --minutes 60 --seed 1 --out "$W/sp6"
timeit swarmplan-cpfa-30-60min "$W" "$SP" sim --scenario swarmathon-final --strategy cpfa --rovers 30 \
  --minutes 60 --seed 1 --out "$W/sp30"
