#!/usr/bin/env bash
# Checks that every C++ file of the project is formatted as .clang-format says (exit 1
# naming the files that are not; `clang-format -i FILE` fixes one). Installs clang-format
# when it is missing. Part of the test command.
set -euo pipefail
cd "$(dirname "$0")/.."
EXTRA_PACKAGES=clang-format ./scripts/setup.sh > /dev/null
mapfile -t files < <(git ls-files '*.cpp' '*.h' 2>/dev/null || find src include test examples -name '*.cpp' -o -name '*.h')
unformatted=()
for file in "${files[@]}"; do
  if ! clang-format --dry-run --Werror "$file" > /dev/null 2>&1; then unformatted+=("$file"); fi
done
if ((${#unformatted[@]})); then
  echo "check_format: ${#unformatted[@]} of ${#files[@]} files differ from .clang-format (fix with clang-format -i):"
  printf '  %s\n' "${unformatted[@]}"
  exit 1
fi
echo "check_format: ${#files[@]} files formatted as .clang-format says"
