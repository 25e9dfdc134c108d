//! `GpConfig` read from TOML, the form the command line will load: defaults fill missing keys,
//! misspelt keys and bad values are errors that name the key.

use gp_core::{Adjust, GpConfig, Selection};

#[test]
fn paper_config_in_toml() {
    let c: GpConfig = toml::from_str(
        r#"
        population_size = 1000
        generations = 1000
        max_depth = 15
        crossover_prob = 0.8
        reproduction_prob = 0.1
        mutation_prob = 0.1
        selection = { method = "overselect_koza" }
        "#,
    )
    .unwrap();
    assert_eq!(c, GpConfig::default());
    c.validate().unwrap();
}

#[test]
fn other_selections_and_options_in_toml() {
    let c: GpConfig = toml::from_str(
        r#"
        population_size = 200
        elitism = 2
        adjust = "inverse_error"
        fitness_target = -0.01
        [selection]
        method = "tournament"
        size = 7
        "#,
    )
    .unwrap();
    assert_eq!(c.selection, Selection::Tournament { size: 7 });
    assert_eq!(c.adjust, Adjust::InverseError);
    assert_eq!(c.elitism, 2);
    assert_eq!(c.max_depth, 15);
    c.validate().unwrap();
    let lil: GpConfig =
        toml::from_str("selection = { method = \"overselect_lilgp\", cutoff = 0.32 }").unwrap();
    assert_eq!(
        lil.selection,
        Selection::OverselectLilgp {
            cutoff: Some(0.32),
            proportion: 0.8
        }
    );
}

#[test]
fn mistakes_in_toml_are_reported_by_name() {
    let e = toml::from_str::<GpConfig>("max_dept = 15").unwrap_err();
    assert!(e.to_string().contains("max_dept"), "{e}");
    let e = toml::from_str::<GpConfig>("selection = { method = \"tournament\", sise = 3 }")
        .unwrap_err();
    assert!(e.to_string().contains("sise"), "{e}");
    let e = toml::from_str::<GpConfig>("selection = { method = \"best\" }").unwrap_err();
    assert!(e.to_string().contains("best"), "{e}");
    let c: GpConfig = toml::from_str("mutation_prob = 0.2").unwrap();
    let e = c.validate().unwrap_err();
    assert_eq!(e.field, "crossover_prob");
    assert!(e.to_string().contains("1.1"), "{e}");
}
