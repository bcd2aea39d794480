#!/usr/bin/env bash
# The linux64 and win64 binaries of the packaged FMU against each other (make test-platforms):
# the C driver tests/c/platform_driver.c, built with gcc and with mingw from the one header
# include/fmi2_interface.h, runs on Linux and under Wine:
#   1. the refusals that need no Python, on each platform;
#   2. healthy, outer-defect and three-defects-on-a-track runs of 20 ms: outputs after every
#      step and the serialized FMU state must be byte-identical between the platforms;
#   3. the Linux FMU state restored on both platforms continues exactly as the uninterrupted
#      Linux run.
# Usage: tests/platforms.sh FMU MODEL_DESCRIPTION WORK_DIR
set -euo pipefail
fmu=$1 xml=$(realpath "$2") work=$3
wine=/usr/lib/wine/wine64
mkdir -p "$work"
work=$(realpath "$work")
here=$(dirname "$(realpath "$0")")

python3 - "$fmu" "$work" <<'PY'
import sys, zipfile
fmu, work = sys.argv[1:]
with zipfile.ZipFile(fmu) as archive:
    names = set(archive.namelist())
    for entry, target in [("binaries/linux64/AxleBoxBearing.so", "AxleBoxBearing.so"),
                          ("binaries/win64/AxleBoxBearing.dll", "AxleBoxBearing.dll")]:
        if entry not in names:
            sys.exit(f"{fmu} has no {entry}")
        open(f"{work}/{target}", "wb").write(archive.read(entry))
PY

echo "== the DLL's exports and imports"
# Exactly the 34 functions of the header, and only Windows system DLLs imported.
expected=$(grep -o 'fmi2[A-Za-z]*TYPE(' "$here/../include/fmi2_interface.h" | sed 's/TYPE($//' | sort)
exported=$(x86_64-w64-mingw32-objdump -p "$work/AxleBoxBearing.dll" \
    | sed -n '/\[Ordinal\/Name Pointer\] Table/,/^$/p' | grep -o 'fmi2[A-Za-z]*' | sort)
if [[ "$exported" != "$expected" ]]; then
    echo "the DLL exports differ from include/fmi2_interface.h:" >&2
    diff <(echo "$expected") <(echo "$exported") >&2 || true
    exit 1
fi
echo "exports: $(echo "$exported" | wc -l) fmi2 functions, as declared"
imports=$(x86_64-w64-mingw32-objdump -p "$work/AxleBoxBearing.dll" | awk '/DLL Name:/ {print $3}' | sort)
system='^(KERNEL32|msvcrt|ntdll|USERENV|WS2_32|bcryptprimitives|api-ms-win-core-[a-z0-9-]+)\.dll$'
if grep -Evi "$system" <<< "$imports"; then
    echo "the DLL imports a non-system DLL (above)" >&2
    exit 1
fi
echo "imports: $(echo $imports)"

flags=(-std=c99 -Wall -Wextra -Werror -O1)
gcc "${flags[@]}" -g -o "$work/platform_driver" "$here/c/platform_driver.c" -ldl -lm
x86_64-w64-mingw32-gcc "${flags[@]}" -o "$work/platform_driver.exe" "$here/c/platform_driver.c"
# Wine 8 has no bcryptprimitives.dll; the stand-in beside the driver is found first.
x86_64-w64-mingw32-gcc "${flags[@]}" -shared -o "$work/bcryptprimitives.dll" \
    "$here/c/wine_bcryptprimitives.c" -ladvapi32

export WINEPREFIX="$work/wineprefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
cd "$work"
linux() { ./platform_driver ./AxleBoxBearing.so "$xml" "$@"; }
windows() { "$wine" platform_driver.exe AxleBoxBearing.dll "$xml" "$@"; }

# Wine makes its prefix on first use and prints, harmlessly, that it cannot start
# syswow64\rundll32.exe (a 64-bit-only Wine has no 32-bit part). Made here, quietly, so that the
# test's own output has only the test in it; a prefix that cannot be made fails the first run.
"$wine" wineboot --init > "$work/wineboot.log" 2>&1 || true

echo "== refusals"
linux refusals
windows refusals

same() {
    if cmp -s "$1" "$2"; then
        echo "identical: $1 $2 ($(stat -c %s "$1") bytes)"
    else
        echo "DIFFERENT: $1 $2" >&2
        cmp "$1" "$2" | head -3 >&2 || true
        exit 1
    fi
}

for case in healthy outer defects-track; do
    echo "== $case"
    linux run "$case" "linux-$case"
    windows run "$case" "win-$case"
    same "linux-$case.outputs" "win-$case.outputs"
    same "linux-$case.state" "win-$case.state"
    same "linux-$case.continued" "win-$case.continued"
done

echo "== a strict master (stops at any status above fmi2OK) runs ordinary runs to their end"
for case in contact-loss coarse-substep; do
    linux strict "$case"
    windows strict "$case"
done

echo "== the Linux FMU state restored on each platform"
for case in outer defects-track; do
    linux resume "linux-$case.state" "linux-resumed-$case"
    windows resume "linux-$case.state" "win-resumed-$case"
    same "linux-resumed-$case.outputs" "linux-$case.continued"
    same "win-resumed-$case.outputs" "linux-$case.continued"
done
echo "platforms: linux64 and win64 agree bit for bit"
