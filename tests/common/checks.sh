# Shared by the shell tests (sourced): `check DESCRIPTION RESULT` prints ok/FAIL and counts
# failures in $fails; `setKey FILE KEY VALUE` replaces (or appends) a top-level `KEY VALUE;`
# entry of a dictionary; `entries FIELD_FILE` prints the entries of an ascii field list
# (lagrangian/<cloud>/<field>) one per line without parentheses, `count FIELD_FILE` their
# number.
fails=0
check() { # description, condition result (take $? into a variable first when the
           # description has a $(...): its expansion resets $?)
    if [ "$2" -eq 0 ]; then echo "ok   $1"; else echo "FAIL $1"; fails=$((fails+1)); fi
}
setKey() { # file key value
    if grep -q "^$2 " "$1"; then sed -i "s|^$2 .*|$2 $3;|" "$1"; else echo "$2 $3;" >> "$1"; fi
}
entries() { # ascii field file
    awk '/^\/\/ \* \*/{h=1; next} h&&/^\($/{on=1; next} on&&/^\)$/{exit} on{gsub(/[()]/,""); print}' "$1"
}
count() { entries "$1" | wc -l; }
# ./plotSettling in case DIR: with gnuplot it writes settling.png, without it exits 0 with
# a note. Checks either under the label LABEL; the log goes to LOG.
checkPlotSettling() { # dir label log
    if command -v gnuplot > /dev/null 2>&1; then
        (cd "$1" && ./plotSettling > "$3" 2>&1) && [ -s "$1/settling.png" ]
        check "$2: plotSettling writes settling.png" $?
    else
        (cd "$1" && ./plotSettling > "$3" 2>&1) && grep -q "gnuplot is not installed" "$3"
        check "$2: plotSettling without gnuplot: a note, exit 0" $?
    fi
}
