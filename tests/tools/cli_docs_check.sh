#!/usr/bin/env bash
# The man page and the bash completion the build wrote agree with --help:
# - every option each subcommand's --help lists is in the man page and is what completing "-"
#   after that subcommand offers, no more and no fewer;
# - an option whose --help type is a set ({phong,blinn,pbr}) completes to exactly that set;
# - the subcommands complete from the first word;
# - the man page's environment variables are those of docs/command-line.md's Environment table.
#   cli_docs_check.sh VKPHONG MAN_PAGE.gz COMPLETION COMMAND_LINE_MD
set -euo pipefail
vkphong=$1 man_page=$2 completion=$3 command_line_md=$4
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

man_text=$(zcat "$man_page")
# shellcheck source=/dev/null
source "$completion"

# complete WORD...: what _vkphong offers for the last word of "vkphong WORD...", sorted, one a line.
complete_words() {
    COMP_WORDS=(vkphong "$@")
    COMP_CWORD=$#
    COMPREPLY=()
    _vkphong
    printf '%s\n' "${COMPREPLY[@]}" | sort
}

# The subcommands, from the root --help's "Subcommands:" block.
mapfile -t commands < <("$vkphong" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF { print $1 }')
((${#commands[@]} >= 6)) || fail "root --help lists ${#commands[@]} subcommands"
expected=$(printf '%s\n' "${commands[@]}" --help --version | sort)
[[ $(complete_words "") == "$expected" ]] || fail "the first word completes to $(complete_words "" | tr '\n' ' ')"

for command in "${commands[@]}"; do
    help=$("$vkphong" "$command" --help)
    # Option lines start with two spaces and a dash: "  -o,--output TEXT ...".
    options=$(grep -E '^  -' <<<"$help" | awk '{ print $1 }' | tr ',' '\n' | grep -E '^-' | sort -u)
    [[ -n $options ]] || fail "$command --help lists no options"
    for option in $options; do
        grep -qF -- "\\fB${option//-/\\-}\\fR" <<<"$man_text" || fail "man page lacks $command $option"
    done
    offered=$(complete_words "$command" - | grep -E '^-' | sort -u)
    [[ $offered == "$options" ]] ||
        fail "$command: completion offers [$(tr '\n' ' ' <<<"$offered")] for [$(tr '\n' ' ' <<<"$options")]"
    # "  --shading TEXT:{phong,blinn,pbr} ...": the value after the option completes to the set.
    while read -r option type; do
        values=$(sed -E 's/.*\{([^}]*)\}.*/\1/' <<<"$type" | tr ',' '\n' | sed 's/->.*//' | sort)
        offered=$(complete_words "$command" "$option" "")
        [[ $offered == "$values" ]] ||
            fail "$command $option completes to [$(tr '\n' ' ' <<<"$offered")], not [$(tr '\n' ' ' <<<"$values")]"
    done < <(grep -E '^  --?[a-z-]+ [A-Z]+:\{' <<<"$help" | awk '{ print $1, $2 }')
done

# Environment: the names in the first column of docs' table against the man page's .TP entries.
docs_variables=$(sed -n '/^## Environment/,/^## /p' "$command_line_md" | grep -E '^\| `' | cut -d'|' -f2 |
                 grep -oE '`[A-Z_]+`' | tr -d '`' | sort -u)
man_variables=$(sed -n '/^\.SH ENVIRONMENT/,/^\.SH /p' <<<"$man_text" | grep -A1 '^\.TP' | sed 's/\\f[BIR]//g' |
                grep -oE '[A-Z][A-Z_]{2,}' |
                sort -u)
[[ $docs_variables == "$man_variables" ]] ||
    fail "environment: docs [$(tr '\n' ' ' <<<"$docs_variables")] man [$(tr '\n' ' ' <<<"$man_variables")]"

if ((failures)); then
    echo "$failures failure(s)"
    exit 1
fi
echo "man page and completion agree with --help for ${#commands[@]} subcommands"
