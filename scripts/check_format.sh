#!/usr/bin/env bash
# Every C++ file that git tracks is as clang-format 14 writes it (.clang-format). Prints the files that
# are not and exits 1; `make format` rewrites them. Run by ctest (clang_format) and so by `make test`.
set -u
cd "${1:-$(dirname "$0")/..}" || exit 1
tool=$(command -v clang-format-14 || command -v clang-format) || { echo "check_format: clang-format-14 is not installed (scripts/install-deps.sh installs it)" >&2; exit 1; }
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
else
  mapfile -t files < <(find . -path ./build -prune -o \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print)
fi
# One run over all files (a process per file took minutes on a busy machine); its warnings name them.
off=$("$tool" --dry-run "${files[@]}" 2>&1 | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: warning: code should be clang-formatted.*/\1/p' | sort -u)
if [ -n "$off" ]; then
  printf 'off-format (make format rewrites them):\n' >&2
  printf '  %s\n' $off >&2
  exit 1
fi
echo "clang-format: ${#files[@]} files as .clang-format writes them"
