# Each reader's size limits end the command with exit code 3 (an input error)
# and a message naming the file, the line and the limit.
source "$(dirname "$0")/lib.sh"
data="$SEXTANT_SOURCE_DIR/tests/data"

expect_exit 3 exact --pomdp "$data/pomdp/bad/name-too-long.pomdp" --depth 1
expect_contains "$SCRATCH/err" "name-too-long.pomdp:5: text: expected words and numbers of at most 256 characters"

expect_exit 3 plan --planner adaptive --scenario "$data/scenarios/bad/deep_nesting.json"
expect_contains "$SCRATCH/err" "deep_nesting.json:2: (parse): expected arrays and objects nested at most 64 deep"

expect_exit 3 deploy --grid 2 --sensors 1 --method exact --prior-cov "$data/prior/bad/number-too-long.csv"
expect_contains "$SCRATCH/err" "number-too-long.csv:3: row 1, column 2: expected a number of at most 64 characters"

# A file too large is refused from its size, before it is read (sparse: no disk used).
truncate -s 1048577 "$SCRATCH/huge.json"
expect_exit 3 plan --planner adaptive --scenario "$SCRATCH/huge.json"
expect_contains "$SCRATCH/err" "huge.json: file: expected at most 1048576 bytes, got 1048577"
echo "ok"
