//! Every parser's fuzz target (`evobiped_fuzz::targets`) for a bounded number of inputs: the
//! corpus files, then `FUZZ_INPUTS` mutants each (default `evobiped_fuzz::DEFAULT_INPUTS`).
//! `scripts/fuzz.sh [N]` runs these with more.

use evobiped_fuzz::{fuzz_test, targets};

fuzz_test!(ctl, targets::CTL_TOKENS, targets::SEXPR_TOKENS);
fuzz_test!(sexpr, targets::SEXPR_TOKENS);
fuzz_test!(runconfig, targets::RUNCONFIG_TOKENS);
fuzz_test!(body_model, targets::BODY_MODEL_TOKENS);
fuzz_test!(state_json, targets::STATE_JSON_TOKENS);
fuzz_test!(checkpoint, targets::CHECKPOINT_TOKENS);
