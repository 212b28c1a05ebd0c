# flexhub: the two set-up commands of README.md live here.
#   make report   the main job: regenerate the comparisons report
#   make test     install what the tests need, then run them
# Both install their prerequisites themselves (idempotent).

.PHONY: setup test report check long fuzz

setup:
	bash scripts/setup.sh

test: setup
	cargo test --workspace --release
	# the f64 build's conservation claim (issue 14: drift <= 1e-6 in double precision)
	cargo test --release -p flexhub-rapier --features f64 --test hook_free_body

report: setup
	cargo run --release -- report --out comparisons/report --readme README.md
	cargo run --release -- report --quick --no-progress --out comparisons/report-quick
	bash scripts/check_animation.sh comparisons/report/spinup_animation.svg

check: test
	cargo fmt --all --check
	cargo clippy --workspace --all-targets --release -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --release

# The robustness runs too slow for CI (ROBUSTNESS.md): 10^6-step long runs
# (ignored tests) and a bounded cargo-fuzz run (default 300 s per target).
long:
	cargo test --release -p flexhub-beam --test long_run -- --ignored --nocapture
	cargo test --release -p flexhub-rapier --test hook_long_run -- --ignored --nocapture

fuzz:
	bash scripts/fuzz.sh $(or $(FUZZ_SECONDS),300)
