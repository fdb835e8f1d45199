# The problem lightdark-policies (docs/lightdark.md): LightDark1D with frontier
# policies at the tree's leaves. At b0 the tree values walking right (into the
# light) above declaring; a short mission walks right first; the same seed
# gives the same mission; and the focused planner, whose bounds cover the
# policies, certifies the full planner's action and flies its mission.
source "$(dirname "$0")/lib.sh"

small=(--depth 2 --obs-samples 4 --particles 30)
expect_exit 0 plan --problem lightdark-policies "${small[@]}" --planner full --json
json_get 'd["q"][2] > d["q"][1] and d["action"] == 2' | grep -q True ||
  fail "lightdark-policies: walking right is not valued above declaring at b0: $(json_get 'd["q"]')"
expect_exit 0 run --problem lightdark-policies "${small[@]}" --steps 3 --seed 2 --json
json_get 'd["problem"] == "lightdark-policies" and d["actions"][0] == 2' | grep -q True ||
  fail "lightdark-policies: the mission does not start toward the light: $(json_get 'd["actions"]')"
cp "$SCRATCH/out" "$SCRATCH/first.json"
expect_exit 0 run --problem lightdark-policies "${small[@]}" --steps 3 --seed 2 --json
python3 - "$SCRATCH/first.json" "$SCRATCH/out" <<'PY' || fail "lightdark-policies: the same seed gave another mission"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["actions"] == b["actions"] and a["discounted_return"] == b["discounted_return"], (a, b)
PY
expect_same_as_full lightdark-policies "${small[@]}" --seed 2
echo "lightdark-policies: ok"
