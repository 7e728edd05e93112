#!/usr/bin/env bash
# The house habits (docs/testing.md "Style"), checked on every C++ file the project tracks:
#   clang_format   each file is what clang-format makes of it under .clang-format (`make format`)
#   self_contained no file cites something outside the project or an issue tracker: the project
#                  cites its own docs/ and the literature
#   check_style.sh SOURCE_DIR clang_format|self_contained
set -euo pipefail
src=$1; what=$2
cd "$src"
if [ -d .git ] || git rev-parse --git-dir > /dev/null 2>&1; then
  mapfile -t cxx < <(git ls-files '*.cpp' '*.hpp')
  mapfile -t all < <(git ls-files ':!tests/bad_input/*' ':!tests/fuzz/corpus/*' ':!tests/style/check_style.sh')
else  # a source tarball: the same files by name
  mapfile -t cxx < <(find . -path './build*' -prune -o \( -name '*.cpp' -o -name '*.hpp' \) -type f -print)
  mapfile -t all < <(find . -path './build*' -prune -o -path ./.git -prune -o -path ./tests/bad_input -prune -o -path ./tests/fuzz/corpus -prune \
                       -o -type f ! -name check_style.sh -print)
fi
case $what in
  clang_format)
    formatter=$(command -v clang-format-14 || command -v clang-format || true)
    if [ -z "$formatter" ]; then echo "clang-format is not installed (scripts/install-deps.sh installs clang-format-14)"; exit 1; fi
    bad=()
    for f in "${cxx[@]}"; do
      "$formatter" --style=file "$f" | cmp -s - "$f" || bad+=("$f")
    done
    if [ ${#bad[@]} -gt 0 ]; then
      echo "style: ${#bad[@]} of ${#cxx[@]} files differ from clang-format (.clang-format); run 'make format'. First:"
      "$formatter" --style=file "${bad[0]}" | diff "${bad[0]}" - | head -20 || true
      printf '  %s\n' "${bad[@]}"
      exit 1
    fi
    echo "style: all ${#cxx[@]} C++ files follow .clang-format"
    ;;
  self_contained)
    # A design card or a reference folder outside the repository, or an issue number.
    pattern='DESIGN\.md|\.\./shared/|"shared", *"reference"|shared/reference|\b[Ii]ssues? #?[0-9]+\b|\b[Tt]asks? #?[0-9]+\b'
    if grep -nIE "$pattern" -- "${all[@]}"; then
      echo "style: the lines above cite something outside the project (cite its docs/ or the literature instead)"
      exit 1
    fi
    echo "style: no file of ${#all[@]} cites outside the project"
    ;;
  *) echo "check_style.sh: unknown check '$what'"; exit 2 ;;
esac
