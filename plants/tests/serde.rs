//! Configuration files: round trips and rejections (feature `serde`).
