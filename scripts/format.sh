#!/usr/bin/env bash
# Formats every C++ file of the repository (tracked, or new and not ignored) with the root
# .clang-format, using Debian's clang-format.
#   bash scripts/format.sh           # format in place
#   bash scripts/format.sh --check   # name every unformatted file and fail; change nothing
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null ||
  { echo "error: clang-format: not installed (apt-get install clang-format)" >&2; exit 2; }
files=()
while IFS= read -r f; do [ -f "$f" ] && files+=("$f"); done < <(
  git ls-files --cached --others --exclude-standard -- '*.h' '*.hpp' '*.cpp' | sort -u)
if [ "${1:-}" = "--check" ]; then
  # One clang-format process for the whole tree; each finding names its file first.
  bad=$(clang-format --dry-run --Werror "${files[@]}" 2>&1 | grep -oE '^[^:]+:[0-9]+:[0-9]+: error' |
    cut -d: -f1 | sort -u || true)
  if [ -n "$bad" ]; then
    while IFS= read -r f; do echo "error: $f: not formatted (run bash scripts/format.sh)" >&2; done <<<"$bad"
    exit 1
  fi
  echo "format: ${#files[@]} files formatted" >&2
  exit 0
fi
clang-format -i "${files[@]}"
