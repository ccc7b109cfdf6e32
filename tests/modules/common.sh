# Shared by the modules tests: $LOBE (the executable), $SRC (the source tree), a temporary folder
# $TMP removed at exit, and fail/expect helpers.
set -u
LOBE=$1
SRC=$2
TMP=$(mktemp -d /tmp/lobe-modules-XXXXXX)
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
# expect_status WANT ACTUAL WHAT
expect_status() {
    if [ "$2" != "$1" ]; then fail "$3: exit status $2, expected $1"; fi
}
finish() {
    if [ "$failures" != 0 ]; then
        echo "$failures failure(s)"
        exit 1
    fi
    echo "PASS"
}
