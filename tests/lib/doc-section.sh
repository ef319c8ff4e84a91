# doc-section.sh: sourced by the benchmark scripts that write a generated
# section of docs/performance.md, so that every such section says the same
# things about where it came from and is replaced the same way.
#
#   doc_provenance ROOT        sets DOC_COMMIT (short hash) and DOC_DIRTY (a
#                              mark, empty for a clean tree); call it before
#                              the run touches anything in the tree
#   doc_replace_section DOC NAME SECTION_FILE
#                              replaces the text between "<!-- NAME:begin" and
#                              "<!-- NAME:end -->" in DOC (markers included)
#                              by SECTION_FILE; fails, saying so, without them

doc_provenance() {
  local root=$1
  DOC_DIRTY=""
  [ -n "$(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null)" ] &&
    DOC_DIRTY=" **(dirty tree: uncommitted changes, figures not reproducible from the commit)**"
  DOC_COMMIT=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
}

doc_replace_section() {
  local doc=$1 name=$2 section=$3 tmp
  grep -q "<!-- $name:begin" "$doc" && grep -q "<!-- $name:end -->" "$doc" ||
    { echo "$doc has no $name markers; the section is in $section" >&2; return 1; }
  tmp=$(mktemp)
  awk -v section="$section" -v begin="<!-- $name:begin" -v end="<!-- $name:end -->" '
    index($0, begin) == 1 { while ((getline line < section) > 0) print line; skip = 1; next }
    index($0, end) == 1 { skip = 0; next }
    !skip { print }' "$doc" >"$tmp"
  cp "$tmp" "$doc" && rm -f "$tmp"
}
