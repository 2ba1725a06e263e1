//! A demo's knobs as one typed struct: [`knob_table!`](crate::knob_table)
//! declares it once, and from that one declaration come both the
//! [`KnobSpec`] table (what `--set` parses, `--knobs` lists and the window
//! edits) and the struct the demo reads, a field a knob.
//!
//! The untyped [`Knobs`] store stays the parser and the editor; a demo reads
//! its struct from it once ([`KnobSet::read`], [`Knobs::typed`]), by
//! position, in its `new` and `knobs_changed`. So a misspelt knob is a field
//! that does not exist, a compile error, and a knob of the wrong kind cannot
//! be asked for: the struct's field types are the table's kinds.

use crate::{KnobSpec, KnobValue, Knobs};
use std::path::PathBuf;

/// A struct of knobs declared with [`knob_table!`](crate::knob_table): its
/// table, and how it reads itself from a store of that table.
pub trait KnobSet: Sized {
    /// How many knobs the struct holds (a nested set counts all of its own).
    const LEN: usize;

    /// Appends the declarations, in the struct's order.
    fn push_specs(specs: &mut Vec<KnobSpec>);

    /// Reads the struct's fields from `reader`, which stands at its first knob.
    fn read_from(reader: &mut KnobReader<'_>) -> Self;

    /// The declarations, in order: the demo's `--knobs` table.
    fn specs() -> Vec<KnobSpec> {
        let mut specs = Vec::with_capacity(Self::LEN);
        Self::push_specs(&mut specs);
        specs
    }

    /// The struct from a store made from [`Self::specs`]: every field its
    /// knob's current value.
    fn read(knobs: &Knobs) -> Self {
        debug_assert_eq!(knobs.own_len(), Self::LEN, "knobs of {} read as another demo's struct", knobs.demo());
        Self::read_from(&mut KnobReader { knobs, next: 0 })
    }
}

/// The values of a choice knob: an enum declared with
/// [`knob_choice!`](crate::knob_choice), a variant a name.
pub trait KnobChoice: Copy + Default + PartialEq + 'static {
    /// Every choice, in the knob's order.
    const ALL: &'static [Self];
    /// Their names on the command line, in the same order.
    const NAMES: &'static [&'static str];

    /// The position of this choice in [`Self::ALL`].
    fn index(self) -> usize;

    /// This choice's name on the command line.
    fn name(self) -> &'static str {
        Self::NAMES.get(self.index()).copied().unwrap_or_default()
    }

    /// The choice at position `index`, if there is one.
    fn from_index(index: usize) -> Option<Self> {
        Self::ALL.get(index).copied()
    }
}

/// A field type a knob's value reads as: `f64`, an integer type, `bool`,
/// `[f64; 3]`, `Option<PathBuf>` and the choice enums.
pub trait KnobField: Sized + Default {
    /// The field from a knob's value (`path`: the file a file knob names),
    /// `None` where the value is of another kind or out of the type's range.
    fn from_value(value: &KnobValue, path: Option<&str>) -> Option<Self>;
}

/// The integer types an `int` knob may be read as (what `knob_table!`
/// checks an `int` field's type against).
pub trait KnobInt: KnobField + TryFrom<i64> {}

impl KnobField for f64 {
    fn from_value(value: &KnobValue, _: Option<&str>) -> Option<Self> {
        match value {
            KnobValue::Float(x) => Some(*x),
            _ => None,
        }
    }
}

impl KnobField for bool {
    fn from_value(value: &KnobValue, _: Option<&str>) -> Option<Self> {
        match value {
            KnobValue::Bool(b) => Some(*b),
            _ => None,
        }
    }
}

impl KnobField for [f64; 3] {
    fn from_value(value: &KnobValue, _: Option<&str>) -> Option<Self> {
        match value {
            KnobValue::Color(rgb) => Some(*rgb),
            _ => None,
        }
    }
}

impl KnobField for Option<PathBuf> {
    fn from_value(value: &KnobValue, path: Option<&str>) -> Option<Self> {
        match value {
            KnobValue::File(0) => Some(None),
            KnobValue::File(_) => path.map(|p| Some(PathBuf::from(p))),
            _ => None,
        }
    }
}

macro_rules! int_fields {
    ($($t:ty),*) => {$(
        impl KnobField for $t {
            fn from_value(value: &KnobValue, _: Option<&str>) -> Option<Self> {
                match value {
                    KnobValue::Int(x) => Self::try_from(*x).ok(),
                    _ => None,
                }
            }
        }
        impl KnobInt for $t {}
    )*};
}
int_fields!(u8, u16, u32, u64, usize, i8, i16, i32, i64);

/// Where a struct being read stands in a store: each field takes the next
/// knob's value, in the order [`KnobSet::push_specs`] declared them.
pub struct KnobReader<'a> {
    knobs: &'a Knobs,
    next: usize,
}

impl KnobReader<'_> {
    /// The next knob's value as `T`. The knob is `name` of the table the
    /// struct made, so its value is of `T`'s kind; were it not (the store
    /// made from another table: a bug, which debug builds stop at), its
    /// declared default is read, and failing that `T`'s default.
    pub fn field<T: KnobField>(&mut self, name: &'static str) -> T {
        let i = self.next;
        self.next += 1;
        let (spec, value, path) = self.knobs.slot(i);
        debug_assert!(
            spec.is_some_and(|s| s.name == name),
            "knob #{i} of {} is {:?}, not {name}: the store was not made from this struct's table",
            self.knobs.demo(),
            spec.map(|s| s.name)
        );
        let read =
            value.and_then(|v| T::from_value(v, path)).or_else(|| spec.and_then(|s| T::from_value(&s.default, None)));
        debug_assert!(read.is_some(), "knob {name} of {} does not read as its field's type", self.knobs.demo());
        read.unwrap_or_default()
    }
}

/// A knob's place in the table of the struct that declares it, named by the
/// struct's associated constant of the knob's name (`MaterialKnobs::ambient`):
/// what a demo that writes a value back, or asks whether the user set one,
/// names the knob by instead of a string.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KnobId {
    index: usize,
    name: &'static str,
}

impl KnobId {
    /// Knob `name` at position `index` (what `knob_table!` declares).
    #[doc(hidden)]
    pub const fn new(index: usize, name: &'static str) -> Self {
        Self { index, name }
    }

    /// Its position in the table.
    pub const fn index(self) -> usize {
        self.index
    }

    /// Its name.
    pub const fn name(self) -> &'static str {
        self.name
    }
}

/// Checks at compile time that an `int` knob's field type is an integer type.
#[doc(hidden)]
pub const fn int_field<T: KnobInt>() {}

/// A demo's knobs as a struct, one knob a line: `kind name(args) "help";`,
/// where `kind` and `args` are those of the [`KnobSpec`] constructor of that
/// name after its name and help (`float exposure(0.0, 4.0, 0.1, 1.0) "...";`
/// is `KnobSpec::float("exposure", "...", 0.0, 4.0, 0.1, 1.0)`), so the
/// declaration reads as the `--knobs` listing does. An `int` and a `choice`
/// name their field's type: `int map_size: u32(64, 4096, 1024) "...";` (the
/// range must fit the type, checked at compile time) and
/// `choice view: ShadowMapView(Shadowed) "...";` (an enum of
/// [`knob_choice!`](crate::knob_choice), its default variant). A nested set
/// of knobs shared by several demos is a line `knobs rig: LightRig "...";`,
/// its knobs spliced into the table there.
///
/// The other fields' types follow from their kind: `float` is `f64`,
/// `boolean` `bool`, `color` `[f64; 3]`, `file` `Option<PathBuf>`. Each
/// field's help is its documentation; the struct implements [`KnobSet`] and
/// has, for each knob not nested, an associated [`KnobId`] constant of its
/// name.
#[macro_export]
macro_rules! knob_table {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident {
            $($kind:ident $field:ident $(: $ty:ident)? $(($($arg:tt)*))? $help:literal;)*
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Debug, PartialEq)]
        $vis struct $name {
            $(
                #[doc = $help]
                pub $field: $crate::__knob!(type $kind $($ty)?),
            )*
        }

        impl $crate::KnobSet for $name {
            const LEN: usize = 0 $(+ $crate::__knob!(len $kind $($ty)?))*;

            fn push_specs(specs: &mut ::std::vec::Vec<$crate::KnobSpec>) {
                $($crate::__knob!(spec specs $kind $field $(: $ty)? $(($($arg)*))? $help);)*
            }

            fn read_from(reader: &mut $crate::knob_set::KnobReader<'_>) -> Self {
                Self { $($field: $crate::__knob!(read reader $kind $field $($ty)?),)* }
            }
        }

        #[allow(non_upper_case_globals)]
        impl $name {
            $crate::__knob_ids!([0] $($kind $field $(: $ty)?;)*);
        }
    };
}

/// One line of [`knob_table!`](crate::knob_table): its field's type, its
/// count of knobs, its declaration and how it is read.
#[doc(hidden)]
#[macro_export]
macro_rules! __knob {
    (type float) => { f64 };
    (type int $ty:ident) => { $ty };
    (type boolean) => { bool };
    (type color) => { [f64; 3] };
    (type choice $ty:ident) => { $ty };
    (type file) => { ::core::option::Option<::std::path::PathBuf> };
    (type knobs $ty:ident) => { $ty };

    (len knobs $ty:ident) => { <$ty as $crate::KnobSet>::LEN };
    (len $kind:ident $($ty:ident)?) => { 1 };

    (spec $specs:ident float $field:ident ($min:expr, $max:expr, $step:expr, $default:expr) $help:literal) => {
        $specs.push($crate::KnobSpec::float(stringify!($field), $help, $min, $max, $step, $default))
    };
    (spec $specs:ident int $field:ident : $ty:ident ($min:expr, $max:expr, $default:expr) $help:literal) => {{
        const _: () = {
            $crate::knob_set::int_field::<$ty>();
            assert!(
                $ty::MIN as i128 <= $min as i128 && $max as i128 <= $ty::MAX as i128,
                concat!("the range of knob ", stringify!($field), " does not fit its type ", stringify!($ty))
            );
        };
        $specs.push($crate::KnobSpec::int(stringify!($field), $help, $min, $max, $default))
    }};
    (spec $specs:ident boolean $field:ident ($default:expr) $help:literal) => {
        $specs.push($crate::KnobSpec::boolean(stringify!($field), $help, $default))
    };
    (spec $specs:ident color $field:ident ($max:expr, $default:expr) $help:literal) => {
        $specs.push($crate::KnobSpec::color(stringify!($field), $help, $max, $default))
    };
    (spec $specs:ident choice $field:ident : $ty:ident ($default:ident) $help:literal) => {
        $specs.push($crate::KnobSpec::choice(
            stringify!($field),
            $help,
            <$ty as $crate::KnobChoice>::NAMES,
            $crate::KnobChoice::index($ty::$default),
        ))
    };
    (spec $specs:ident file $field:ident () $help:literal) => {
        $specs.push($crate::KnobSpec::file(stringify!($field), $help))
    };
    (spec $specs:ident knobs $field:ident : $ty:ident $help:literal) => {
        <$ty as $crate::KnobSet>::push_specs($specs)
    };

    (read $reader:ident knobs $field:ident $ty:ident) => { <$ty as $crate::KnobSet>::read_from($reader) };
    (read $reader:ident $kind:ident $field:ident $($ty:ident)?) => { $reader.field(stringify!($field)) };
}

/// The [`KnobId`](crate::KnobId) constants of a
/// [`knob_table!`](crate::knob_table), each at the count of knobs before it.
#[doc(hidden)]
#[macro_export]
macro_rules! __knob_ids {
    ([$at:expr]) => {};
    ([$at:expr] knobs $field:ident : $ty:ident; $($rest:tt)*) => {
        $crate::__knob_ids!([$at + <$ty as $crate::KnobSet>::LEN] $($rest)*);
    };
    ([$at:expr] $kind:ident $field:ident $(: $ty:ident)?; $($rest:tt)*) => {
        #[doc = concat!("Where knob `", stringify!($field), "` is in the table.")]
        pub const $field: $crate::KnobId = $crate::KnobId::new($at, stringify!($field));
        $crate::__knob_ids!([$at + 1] $($rest)*);
    };
}

/// Enums of a choice knob's values, a variant a name:
/// `pub enum Casters { Objects = "objects", None = "none" }` is the choice
/// `objects | none`, its first variant the [`Default`]. Each implements
/// [`KnobChoice`] and so can be a `choice` field of a
/// [`knob_table!`](crate::knob_table).
#[macro_export]
macro_rules! knob_choice {
    ($(
        $(#[$meta:meta])*
        $vis:vis enum $name:ident { $first:ident = $first_name:literal $(, $variant:ident = $variant_name:literal)* $(,)? }
    )*) => {$(
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        $vis enum $name {
            #[doc = concat!("`", $first_name, "`")]
            #[default]
            $first,
            $(
                #[doc = concat!("`", $variant_name, "`")]
                $variant,
            )*
        }

        impl $crate::KnobChoice for $name {
            const ALL: &'static [Self] = &[Self::$first $(, Self::$variant)*];
            const NAMES: &'static [&'static str] = &[$first_name $(, $variant_name)*];

            fn index(self) -> usize {
                self as usize
            }
        }

        impl $crate::knob_set::KnobField for $name {
            fn from_value(value: &$crate::KnobValue, _: ::core::option::Option<&str>) -> ::core::option::Option<Self> {
                match value {
                    $crate::KnobValue::Choice(i) => <Self as $crate::KnobChoice>::from_index(*i),
                    _ => ::core::option::Option::None,
                }
            }
        }
    )*};
}

crate::knob_choice! {
    /// `on | off`: a choice knob whose listing reads better than `true | false`.
    pub enum OnOff { On = "on", Off = "off" }
}

#[cfg(test)]
// The declarations below are `pub`, as a demo's are, inside a private module.
#[allow(unreachable_pub)]
mod tests {
    use super::{KnobChoice, KnobSet, OnOff};
    use crate::{KnobSpec, Knobs};
    use std::path::PathBuf;

    crate::knob_choice! {
        /// A choice of three.
        pub enum Shape { Sphere = "sphere", Torus = "torus", NormalOffset = "normal_offset" }
    }

    crate::knob_table! {
        /// Knobs nested in [`Every`].
        pub struct Inner {
            int taps: u8(1, 9, 3) "taps";
            choice lit: OnOff(Off) "lit";
        }
    }

    crate::knob_table! {
        /// A knob of every kind, and a nested set between them.
        pub struct Every {
            float exposure(0.0, 4.0, 0.1, 1.0) "exposure";
            int size: u32(64, 4096, 1024) "size";
            knobs inner: Inner "the nested set";
            boolean animate(true) "animate";
            choice shape: Shape(Torus) "shape";
            color tint(2.0, [1.0, 0.5, 0.25]) "tint";
            file image() "image";
        }
    }

    /// The table the declaration generates is the one written out by hand,
    /// the nested set's knobs in its place.
    #[test]
    fn the_generated_table_is_the_declared_one() {
        let by_hand = vec![
            KnobSpec::float("exposure", "exposure", 0.0, 4.0, 0.1, 1.0),
            KnobSpec::int("size", "size", 64, 4096, 1024),
            KnobSpec::int("taps", "taps", 1, 9, 3),
            KnobSpec::choice("lit", "lit", &["on", "off"], 1),
            KnobSpec::boolean("animate", "animate", true),
            KnobSpec::choice("shape", "shape", &["sphere", "torus", "normal_offset"], 1),
            KnobSpec::color("tint", "tint", 2.0, [1.0, 0.5, 0.25]),
            KnobSpec::file("image", "image"),
        ];
        assert_eq!(Every::specs(), by_hand);
        assert_eq!((Every::LEN, Inner::LEN), (8, 2));
        let ids = [Every::exposure, Every::size, Every::animate, Every::shape, Every::tint, Every::image];
        let at: Vec<(usize, &str)> = ids.iter().map(|k| (k.index(), k.name())).collect();
        assert_eq!(at, [(0, "exposure"), (1, "size"), (4, "animate"), (5, "shape"), (6, "tint"), (7, "image")]);
        assert_eq!((Inner::taps.index(), Inner::lit.index()), (0, 1));
    }

    /// Each field reads its knob's value, the defaults first and then what
    /// `--set` gave, in the field's own type.
    #[test]
    fn fields_read_their_knobs_by_position() {
        let mut knobs = Knobs::new("every", Every::specs());
        let defaults = Every {
            exposure: 1.0,
            size: 1024,
            inner: Inner { taps: 3, lit: OnOff::Off },
            animate: true,
            shape: Shape::Torus,
            tint: [1.0, 0.5, 0.25],
            image: None,
        };
        assert_eq!(knobs.typed::<Every>(), defaults);
        for set in [
            "exposure=2.5",
            "size=64",
            "taps=9",
            "lit=on",
            "animate=off",
            "shape=normal_offset",
            "tint=0.5",
            "image=a.png",
        ] {
            knobs.set(set).unwrap();
        }
        let read: Every = knobs.typed();
        assert_eq!(
            read,
            Every {
                exposure: 2.5,
                size: 64,
                inner: Inner { taps: 9, lit: OnOff::On },
                animate: false,
                shape: Shape::NormalOffset,
                tint: [0.5; 3],
                image: Some(PathBuf::from("a.png")),
            }
        );
        assert_eq!((read.shape.name(), read.shape.index(), Shape::from_index(3)), ("normal_offset", 2, None));
        let mut fresh = Knobs::new("every", Every::specs());
        assert!(knobs.was_set(Every::shape) && !fresh.was_set(Every::shape));
        fresh.put_float(Every::exposure, 9.0);
        assert_eq!((fresh.typed::<Every>().exposure, fresh.was_set(Every::exposure)), (4.0, false), "clamped, not set");
    }

    /// Reading a store made from another table is a bug, not input: debug
    /// builds stop at it (release builds read each field from the knob in
    /// its place where the kinds agree, else a default, and go on).
    #[test]
    #[cfg(debug_assertions)]
    #[should_panic(expected = "read as another demo's struct")]
    fn a_store_of_another_table_stops_a_debug_build() {
        let _ = Knobs::new("inner", Inner::specs()).typed::<Every>();
    }
}
