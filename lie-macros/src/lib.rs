//! Procedural macros of `lie`. Use them through the `lie` crate, which re-exports them.
//!
//! The crate depends on `lie-core` so that declarations are validated at compile time by the same
//! engine that runs at run time.
