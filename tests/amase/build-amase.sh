#!/usr/bin/env bash
# Compiles AMASE (an OpenAMASE source tree) and our headless launcher
# (SpaplanAmaseRun.java, beside this script) into OUT/classes with
# `javac --release 11`. The AMASE tree is only read.
#
#   build-amase.sh AMASE_DIR OUT
#
# AMASE_DIR is the folder holding OpenAMASE/ (or OpenAMASE itself). The
# public OpenAMASE lacks lib/worldwind.jar: the five GUI files that use it
# (src/Core/avtas/shapefile/*, EsriShapeLayer.java) are left out; nothing
# the headless simulation loads needs them. Exit 77 (ctest: skipped) when
# there is no tree or no JDK; the build is skipped when OUT/stamp is newer
# than every source.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
dir=${1:?usage: build-amase.sh AMASE_DIR OUT}
out=${2:?usage: build-amase.sh AMASE_DIR OUT}
[ -d "$dir/OpenAMASE/src" ] && dir="$dir/OpenAMASE"
# A skipped build leaves no classes behind, so the flights skip too.
skip() { rm -rf "$out/classes" "$out/stamp"; echo "skipped: $1"; exit 77; }
if [ ! -d "$dir/src/Amase" ] || [ ! -d "$dir/src/Core" ] || [ ! -f "$dir/lib/lmcplib.jar" ]; then
  skip "no OpenAMASE tree at $dir (set SPAPLAN_AMASE_DIR)"
fi
if ! command -v javac >/dev/null || ! command -v java >/dev/null; then
  skip "no JDK (javac) found; scripts/bootstrap --amase installs openjdk-17-jdk-headless"
fi
mkdir -p "$out"
list="$out/sources.txt"
# Sorted, so that the same tree gives the same class files.
find "$dir/src/Core" "$dir/src/Amase" "$dir/src/SetupTool" -name '*.java' \
  ! -path '*/avtas/shapefile/*' ! -name EsriShapeLayer.java ! -name RunSetupTool.java | LC_ALL=C sort > "$list"
echo "$here/SpaplanAmaseRun.java" >> "$list"
if [ -f "$out/stamp" ] && [ -z "$(find "$dir/src" "$here/SpaplanAmaseRun.java" -newer "$out/stamp" -name '*.java' -print -quit)" ]; then
  echo "AMASE classes up to date in $out/classes"; exit 0
fi
rm -rf "$out/classes"; mkdir -p "$out/classes"
cp_jars=$(find "$dir/lib" -name '*.jar' ! -name '*-sources.jar' ! -name '*-javadoc.jar' | LC_ALL=C sort | tr '\n' ':')
if ! javac --release 11 -nowarn -encoding UTF-8 -Xmaxerrs 20 -cp "$cp_jars" -d "$out/classes" @"$list" >"$out/javac.log" 2>&1; then
  grep -v '^Note: ' "$out/javac.log"; echo "error: javac failed"; exit 1
fi
# Resources (icons, version files) the classes load from the class path.
for src in Core Amase SetupTool; do
  tar -C "$dir/src/$src" --exclude='*.java' -cf - . | tar -C "$out/classes" -xf -
done
printf '%s\n' "$cp_jars" > "$out/classpath.txt"
touch "$out/stamp"
echo "AMASE built in $out/classes"
