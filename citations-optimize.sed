# Citation fixes for optimize/ and tests/optimize/ (comments only): "(first design §N)" and bare first-design
# section numbers -> the current docs. Apply from the repository root:
#   find optimize tests/optimize -type f \( -name "*.h" -o -name "*.cpp" \) -exec sed -i -f citations-optimize.sed {} +
# The last line is for optimize/skew_energy.h ("docs/design.md" ending the line before).
s|docs/design\.md (first design §2)|docs/design.md §2|g
s|docs/design\.md (first design §3\.1)|docs/design.md §3.1|g
s|docs/design\.md (first design §3\.2)|docs/design.md §3.1|g
s|docs/design\.md (first design §3\.3)|docs/design.md §3.1|g
s|docs/design\.md (first design §3\.4)|docs/design.md §3.2|g
s|docs/design\.md (first design §3\.5)|docs/design.md §3.2|g
s|docs/design\.md (first design §4\.1)|docs/design.md §3.7|g
s|docs/design\.md (first design §5)|docs/design.md §8.3|g
s|the run folder (docs/design\.md (first design §6))|the run folder (docs/architecture.md §4)|g
s|///< E of §3\.4 at the iterate|///< E of docs/design.md §3.2 at the iterate|
s|normal-alignment rotation (§3\.4); 0 turns it off|normal-alignment rotation (docs/design.md §3.2); 0 turns it off|
s|^/// §4\.2)\.$|/// §3.7).|
