//! Rovers from descriptions: Rocky 8 from the family, from `assets/rovers/rocky8.ron` and from
//! `assets/rovers/rocky8.urdf` gives the same numbers; the four-wheel rover and the four-joint arm;
//! bad descriptions refused by file and field.

mod arm4;
mod errors;
mod four_wheels;
mod reference;
mod urdf;
