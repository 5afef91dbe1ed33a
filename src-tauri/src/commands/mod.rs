//! The commands the web view may call; each is a few lines over `curvelab-core`.

mod curve;

pub(crate) use curve::*;
