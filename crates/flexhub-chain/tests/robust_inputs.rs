//! Invariant: the matrix-pencil estimator never panics, hangs or yields NaN
//! on adversarial records (NaN, +-inf, +-0, subnormals, +-1e300 samples or
//! sample intervals, any model order): it returns a typed error or finite
//! poles. Seeded proptest, bounded case counts.

use flexhub_chain::{matrix_pencil, ChainError};
use flexhub_test_support::{config, mixed};
use proptest::prelude::*;

proptest! {
    #![proptest_config(config(64, 101))]

    #[test]
    fn matrix_pencil_is_typed_or_finite(
        delta in mixed(1e-3..0.1), order in 0usize..12, len in 0usize..80, bad in mixed(-1.0..1.0),
        at in 0usize..80,
    ) {
        let mut y: Vec<f64> = (0..len).map(|k| (0.3 * k as f64).sin() + 0.5 * (0.05 * k as f64).cos()).collect();
        if at < len { y[at] = bad; }
        match matrix_pencil(&y, delta, order) {
            Ok(poles) => {
                let text = format!("{poles:?}");
                prop_assert!(!text.contains("NaN") && !text.contains("inf"), "{}", text);
            }
            Err(e) => prop_assert!(
                matches!(e, ChainError::InvalidParameter(_) | ChainError::Estimation { .. }),
                "{:?}", e
            ),
        }
    }

}
