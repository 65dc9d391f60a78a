#!/usr/bin/env bash
# Builds ShellBearing.fmu (FMI 2.0 Co-Simulation) and prints its path.
#
#   fmu/bundle.sh [--shells N] [--stations K] [--out PATH]
#
# N shells (default 4) and K film stations a shell (default 21) fix the variable list, which
# FMI 2.0 cannot change at run time; they are written to resources/shell_bearing.cfg, which
# the binary reads at fmi2Instantiate (the same binary serves every bundle; the GUID changes
# with N and K). The default output is target/fmu/ShellBearing.fmu.
#
# The archive holds modelDescription.xml, binaries/linux64/ShellBearing.so (the release
# build of the cdylib) and resources/.
set -euo pipefail

usage() { sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; }

shells=4
stations=21
out=""
while [ $# -gt 0 ]; do
    case "$1" in
        --shells) shells="${2:?--shells needs a value}"; shift 2 ;;
        --stations) stations="${2:?--stations needs a value}"; shift 2 ;;
        --out) out="${2:?--out needs a value}"; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        *) echo "bundle.sh: unknown argument $1" >&2; usage >&2; exit 2 ;;
    esac
done

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
target="${CARGO_TARGET_DIR:-$root/target}"
case "$target" in /*) ;; *) target="$root/$target" ;; esac
if [ -z "$out" ]; then
    out="$target/fmu/ShellBearing.fmu"
fi
case "$out" in /*) ;; *) out="$PWD/$out" ;; esac

(cd "$root" && cargo build --release --quiet --lib --bin shell-bearing-fmu) >&2

stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT
"$target/release/shell-bearing-fmu" --dir "$stage" --shells "$shells" --stations "$stations" \
    --library "$target/release/libshell_bearing.so"

mkdir -p "$(dirname "$out")"
rm -f "$out"
if command -v zip >/dev/null 2>&1; then
    (cd "$stage" && zip -q -X -r "$out" modelDescription.xml binaries resources)
else
    (cd "$stage" && python3 -m zipfile -c "$out" modelDescription.xml binaries resources)
fi
echo "$out"
