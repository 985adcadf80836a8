# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: every report is an error, leaks included,
# except Mesa's own allocations (tests/sanitizer/lsan.supp).
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
