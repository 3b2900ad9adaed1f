#!/bin/bash
# Command-line test of gcsphDictionary on temporary copies of tests/core/dictionaryCases.
#   gcsphDictionaryTest.sh EXE CASES_DIR WORK_DIR
set -uo pipefail
exe=$1 cases=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cp "$cases"/* "$work"/ && cd "$work" || exit 2
failures=0
check() {  # check NAME EXPECTED ACTUAL
  if [ "$2" != "$3" ]; then
    echo "FAIL $1"; echo "  expected: $(printf '%q' "$2")"; echo "  actual:   $(printf '%q' "$3")"
    failures=$((failures + 1))
  else
    echo "ok   $1"
  fi
}

check entry "2.5" "$("$exe" controlDict -entry endTime)"
check scopedEntry "(0.5 0.5 0)" "$("$exe" controlDict -entry solids/sphere/centre)"
check macroEntry "2.5" "$("$exe" controlDict -entry fluid/cs)"
check includedEntry "1000" "$("$exe" controlDict -entry fluid/rho0)"
check keywords "$(printf 'startTime\nendTime\ndeltaT\nwriteInterval\nbackend\ntitle\nadjustTimeStep\ngravity\nfluid\nprobes\nsolids')" \
  "$("$exe" controlDict -keywords)"
check subKeywords "$(printf 'density\nradius\ncentre')" "$("$exe" controlDict -entry solids/sphere -keywords)"
check dictEntry "$(printf '{\n    density         1500;\n    radius          0.05;\n}')" \
  "$("$exe" controlDict -entry solids/defaults)"

# -set splices the value: the rest of the file stays byte-for-byte.
cp controlDict original
"$exe" controlDict -entry endTime -set 10; check setStatus 0 $?
check setValue "10" "$("$exe" controlDict -entry endTime)"
check setKeepsRest "$(sed 's/^endTime         2.5;/endTime         10;/' original)" "$(cat controlDict)"
"$exe" controlDict -entry solids/sphere/centre -set "(1 2 -3)"; check setVector 0 $?
check setVectorValue "(1 2 -3)" "$("$exe" controlDict -entry solids/sphere/centre)"
"$exe" controlDict -entry gravity -set "(0 -1 0)" && "$exe" controlDict -entry deltaT -set -5e-4; check setNegative 0 $?
check setNegativeValue "-5e-4" "$("$exe" controlDict -entry deltaT)"
# A value in an included file is set in that file.
"$exe" controlDict -entry fluid/nu -set 2e-6; check setIncluded 0 $?
check setIncludedFile "$(printf '// shared defaults\nrho0 1000;\nnu 2e-6;')" "$(cat defaults.inc)"
# A new entry goes before its dictionary's closing brace, indented.
"$exe" controlDict -entry solids/sphere/mass -set 4; check addEntry 0 $?
check addEntryValue "4" "$("$exe" controlDict -entry solids/sphere/mass)"
check addEntryLine "        mass 4;" "$(grep -n 'mass 4;' controlDict | cut -d: -f2-)"
"$exe" controlDict -entry newTop -set word; check addTopEntry "word" "$("$exe" controlDict -entry newTop)"

# Errors: exit 1, the parser's file:line:column message on stderr, the file untouched.
cp controlDict before
"$exe" controlDict -entry endTime -set "1;"; rc=$?
check badSetStatus 1 $rc
check badSetUntouched "$(cat before)" "$(cat controlDict)"
err=$("$exe" controlDict -entry endTime -set "nan" 2>&1 >/dev/null)
check badSetMessage "-set:1:7: error: 'nan' is not a finite number" "$(echo "$err" | grep error:)"
printf 'a 1;\nb (1 2;\n' > broken
err=$("$exe" broken -entry a 2>&1 >/dev/null); rc=$?
check brokenStatus 1 $rc
check brokenMessage "broken:2:7: error: expected a list element or the ')' closing the list opened at line 2, column 3, found ';'" \
  "$(echo "$err" | grep error:)"
err=$("$exe" controlDict -entry solids/sphere/densty 2>&1 >/dev/null); rc=$?
check missingStatus 1 $rc
check missingMessage "controlDict:38:5: error: keyword 'solids/sphere/densty': required entry not found in dictionary 'solids/sphere'; did you mean 'density'?" \
  "$(echo "$err" | grep error:)"
"$exe" -help > help.txt; check helpStatus 0 $?
grep -q -- "-entry" help.txt; check helpListsEntry 0 $?

# -expand: includes and macros resolved, and what it prints reads back the same.
"$exe" controlDict -expand > expanded; check expandStatus 0 $?
grep -q '#include' expanded; check expandHasNoInclude 1 $?
check expandedReadsBack "$("$exe" controlDict -entry fluid/rho0)" "$("$exe" expanded -entry fluid/rho0)"
check expandedMacro "$("$exe" controlDict -entry endTime)" "$("$exe" expanded -entry fluid/cs)"

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
