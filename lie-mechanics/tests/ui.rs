//! Compile-fail cases of `lie::spec!`: one per mistake a user can make, each with the error the
//! compiler prints (`tests/ui/<rule>.stderr`, regenerated with `TRYBUILD=overwrite` and reviewed).

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
