# Helpers for golden cases' cmd scripts (sourced by run-case).

# skip REASON: the case needs something this machine lacks (../shared/data in a user's clone).
skip() { echo "$*" > .skip; exit 0; }

# need_data PATH: skip unless $GV_DATA/PATH exists.
need_data() { [ -e "$GV_DATA/$1" ] || skip "needs $GV_DATA/$1 (../shared/data is not here)"; }
