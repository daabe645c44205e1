//! Values a problem file may write in more than one form: a number or an array of numbers
//! (one per element), a flag or an array of flags, a plain value or a table of options,
//! and tables whose keys are names kept in file order. Each is deserialized by its own
//! visitor, so a wrong type is reported with what was expected (serde's untagged enums
//! would only say that nothing matched).

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use std::fmt;
use std::marker::PhantomData;

/// One value for every element, or an array of values (one per element of a shaped
/// variable, or one per segment).
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum OneOrMany<T> {
    /// The same value for every element.
    One(T),
    /// One value per element.
    Many(Vec<T>),
}

/// A number, or an array of numbers.
pub(crate) type NumOrVec = OneOrMany<f64>;
/// A flag, or an array of flags.
pub(crate) type BoolOrVec = OneOrMany<bool>;

impl<T: Clone> OneOrMany<T> {
    /// The values for `size` elements: `One` repeated, `Many` as given.
    pub(crate) fn values(&self, size: usize) -> Vec<T> {
        match self {
            OneOrMany::One(v) => vec![v.clone(); size],
            OneOrMany::Many(v) => v.clone(),
        }
    }
    /// Every value it holds.
    pub(crate) fn all(&self) -> Vec<T> {
        self.values(1)
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for OneOrMany<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T>(PhantomData<T>);
        impl<'de, T: Deserialize<'de>> Visitor<'de> for V<T> {
            type Value = OneOrMany<T>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a value or an array of values (one per element)")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<Self::Value, A::Error> {
                let mut out = Vec::new();
                while let Some(x) = s.next_element::<T>()? {
                    out.push(x);
                }
                Ok(OneOrMany::Many(out))
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
                T::deserialize(de::value::F64Deserializer::new(v)).map(OneOrMany::One)
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
                T::deserialize(de::value::I64Deserializer::new(v)).map(OneOrMany::One)
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
                T::deserialize(de::value::U64Deserializer::new(v)).map(OneOrMany::One)
            }
            fn visit_bool<E: de::Error>(self, v: bool) -> Result<Self::Value, E> {
                T::deserialize(de::value::BoolDeserializer::new(v)).map(OneOrMany::One)
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
                T::deserialize(de::value::StrDeserializer::new(v)).map(OneOrMany::One)
            }
            fn visit_map<A: MapAccess<'de>>(self, m: A) -> Result<Self::Value, A::Error> {
                T::deserialize(de::value::MapAccessDeserializer::new(m)).map(OneOrMany::One)
            }
        }
        d.deserialize_any(V(PhantomData))
    }
}

/// A plain value `P` (a number, a string or an array) or a table `T` of options.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum OrTable<P, T> {
    /// The plain form.
    Plain(P),
    /// The table form.
    Table(T),
}

impl<'de, P: Deserialize<'de>, T: Deserialize<'de>> Deserialize<'de> for OrTable<P, T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<P, T>(PhantomData<(P, T)>);
        impl<'de, P: Deserialize<'de>, T: Deserialize<'de>> Visitor<'de> for V<P, T> {
            type Value = OrTable<P, T>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a value or a table")
            }
            fn visit_map<A: MapAccess<'de>>(self, m: A) -> Result<Self::Value, A::Error> {
                T::deserialize(de::value::MapAccessDeserializer::new(m)).map(OrTable::Table)
            }
            fn visit_seq<A: SeqAccess<'de>>(self, s: A) -> Result<Self::Value, A::Error> {
                P::deserialize(de::value::SeqAccessDeserializer::new(s)).map(OrTable::Plain)
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
                P::deserialize(de::value::F64Deserializer::new(v)).map(OrTable::Plain)
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
                P::deserialize(de::value::I64Deserializer::new(v)).map(OrTable::Plain)
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
                P::deserialize(de::value::U64Deserializer::new(v)).map(OrTable::Plain)
            }
            fn visit_bool<E: de::Error>(self, v: bool) -> Result<Self::Value, E> {
                P::deserialize(de::value::BoolDeserializer::new(v)).map(OrTable::Plain)
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
                P::deserialize(de::value::StrDeserializer::new(v)).map(OrTable::Plain)
            }
        }
        d.deserialize_any(V(PhantomData))
    }
}

/// A table whose keys are names (states, controls, tables, ...), in file order.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Ordered<T>(pub Vec<(String, T)>);

impl<T> Default for Ordered<T> {
    fn default() -> Self {
        Ordered(Vec::new())
    }
}

impl<T> Ordered<T> {
    /// The entry called `name`.
    pub(crate) fn get(&self, name: &str) -> Option<&T> {
        self.0.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }
    /// Every entry, in file order.
    pub(crate) fn iter(&self) -> impl Iterator<Item = &(String, T)> {
        self.0.iter()
    }
    /// The names, in file order.
    pub(crate) fn names(&self) -> Vec<&str> {
        self.0.iter().map(|(n, _)| n.as_str()).collect()
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Ordered<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T>(PhantomData<T>);
        impl<'de, T: Deserialize<'de>> Visitor<'de> for V<T> {
            type Value = Ordered<T>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a table of named entries")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Self::Value, A::Error> {
                let mut out = Vec::new();
                while let Some((k, v)) = m.next_entry::<String, T>()? {
                    out.push((k, v));
                }
                Ok(Ordered(out))
            }
        }
        d.deserialize_map(V(PhantomData))
    }
}

/// A backend option's value: an integer, a number, a string or a flag (written as the
/// backend's `yes`/`no`).
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum OptValue {
    /// An integer.
    Int(i64),
    /// A number.
    Num(f64),
    /// A string.
    Str(String),
}

impl<'de> Deserialize<'de> for OptValue {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = OptValue;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an integer, a number, a string or true/false")
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<OptValue, E> {
                Ok(OptValue::Int(v))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<OptValue, E> {
                i64::try_from(v)
                    .map(OptValue::Int)
                    .map_err(|_| E::custom(format!("integer {v} is too large")))
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<OptValue, E> {
                Ok(OptValue::Num(v))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<OptValue, E> {
                Ok(OptValue::Str(v.to_string()))
            }
            fn visit_bool<E: de::Error>(self, v: bool) -> Result<OptValue, E> {
                Ok(OptValue::Str(if v { "yes" } else { "no" }.to_string()))
            }
        }
        d.deserialize_any(V)
    }
}
