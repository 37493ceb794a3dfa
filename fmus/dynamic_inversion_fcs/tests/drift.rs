//! The compiled table and GUID agree with the modelDescription.xml the packer writes.

use dynamic_inversion_fcs::DynamicInversionFcs;
use fmi2::Model;

#[test]
fn compiled_variables_match_the_packed_xml() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/DynamicInversionFCS.toml"
    );
    fmi2_md::drift::check_compiled_table(
        path,
        DynamicInversionFcs::GUID,
        DynamicInversionFcs::MODEL_IDENTIFIER,
        DynamicInversionFcs::VARIABLES,
    )
    .unwrap();
}
