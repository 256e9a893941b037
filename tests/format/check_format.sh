#!/usr/bin/env bash
# Every C++ file of the tree follows .clang-format (`make format` fixes it).
# Fails naming the first lines that differ.
set -euo pipefail
cd "$1"
clang_format=${CLANG_FORMAT:-clang-format}
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.inc')
else
  mapfile -t files < <(find src tests bench render \( -name '*.cpp' -o -name '*.h' -o -name '*.inc' \) | sort)
fi
[[ ${#files[@]} -gt 0 ]] || { echo "check_format: no C++ file found under $1" >&2; exit 1; }
"$clang_format" --dry-run --Werror "${files[@]}"
echo "check_format: ${#files[@]} files follow .clang-format"
