# flexhub: the two set-up commands of README.md live here.
#   make report   the main job: regenerate the comparisons report
#   make test     install what the tests need, then run them
# Both install their prerequisites themselves (idempotent).

.PHONY: setup test report check

setup:
	bash scripts/setup.sh

test: setup
	cargo test --workspace --release

report: setup
	cargo run --release -- report --out comparisons/report
	cargo run --release -- report --quick --no-progress --out comparisons/report-quick

check: test
	cargo fmt --all --check
	cargo clippy --workspace --all-targets --release -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --release
