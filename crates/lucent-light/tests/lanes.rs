//! `Model::shade4` (lucent-light's arrays) against four `Model::shade`
//! calls, bit for bit, for every model: `lanes_against_scalar` says on
//! which inputs.

use lucent_light::{lanes::F64x4, lanes_against_scalar};

#[test]
fn batches_of_four_points_shade_as_the_scalar_models_bit_for_bit() {
    for seed in [35, 36] {
        let compared = lanes_against_scalar::<F64x4>((), seed).unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        // 200 + 100 batches and 12 degenerate ones, 16 models, 4 lanes.
        assert_eq!(compared.rows, (200 + 100 + 12) * 16 * 4);
        // From columns: the 3 models in lanes, on the 200 + 12 batches whose
        // lights sit in the same places (the unrelated ones' do not).
        assert_eq!(compared.columns, (200 + 12) * 3 * 4);
    }
}
