# The recipes' option parser (Kaldi's parse_options.sh idea), sourced by a script after it has
# set its defaults:
#
#   nj=2 stats="" train=false contexts=()
#   . "$root/recipes/utils/parse_options.sh"
#
# Every "--some-name VALUE" sets the variable some_name, which must exist (an option nobody
# declared is an error, exit 2). A variable whose default is true or false is a switch:
# "--train" sets it true. An array variable collects: every "--context X" appends X. Parsing
# stops at the first argument that is not an option (or after "--"); what is left stays in
# "$@". "-h" / "--help" prints the script's opening comment and exits 0.

_po_help() {
  awk 'NR == 1 && /^#!/ { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"
}

while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) _po_help; exit 0 ;;
    --) shift; break ;;
    --*) ;;
    *) break ;;
  esac
  _po_name=${1#--}
  _po_var=${_po_name//-/_}
  if [[ ! "$_po_var" =~ ^[a-z][a-z0-9_]*$ ]] || ! declare -p "$_po_var" >/dev/null 2>&1 || [[ "$_po_var" == _po_* ]]; then
    echo "$0: unknown option $1 (see --help)" >&2
    exit 2
  fi
  _po_decl=$(declare -p "$_po_var")
  if [[ "$_po_decl" == "declare -a"* ]]; then
    [ $# -ge 2 ] || { echo "$0: $1 needs a value" >&2; exit 2; }
    eval "$_po_var+=(\"\$2\")"
    shift 2
  elif [ "${!_po_var}" = true ] || [ "${!_po_var}" = false ]; then
    printf -v "$_po_var" true
    shift
  else
    [ $# -ge 2 ] || { echo "$0: $1 needs a value" >&2; exit 2; }
    printf -v "$_po_var" '%s' "$2"
    shift 2
  fi
done
unset _po_name _po_var _po_decl
# SPDX-License-Identifier: GPL-3.0-or-later
