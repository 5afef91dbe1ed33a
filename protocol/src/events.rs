//! The events the desktop shell sends the page, each with its name and the type of its payload
//! in one line of [`with_events!`]. The shell emits them through [`Event`] (so a payload of the
//! wrong type fails to compile), and the UI's `Events` type (`ui/src/protocol.gen.ts`), written
//! from the same list, types `api.ts`'s listeners and the browser's drops (`web/backend.ts`).

use std::marker::PhantomData;

use serde::Serialize;
use ts_rs::{Config, TS};

use crate::dto::{Chosen, OpenedProject};
use crate::error::AppError;

/// An event: its name, and the type of its payload.
#[derive(Debug)]
pub struct Event<T> {
    /// The name the page listens to.
    pub name: &'static str,
    payload: PhantomData<fn(T)>,
}

impl<T> Clone for Event<T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T> Copy for Event<T> {}

impl<T: Serialize> Event<T> {
    const fn new(name: &'static str) -> Self {
        Self {
            name,
            payload: PhantomData,
        }
    }
}

/// Why a dropped file was not opened, for the page to show.
#[derive(Debug, Clone, Serialize, TS)]
pub struct OpenFailed {
    /// The dropped file, as it is shown (empty when no single file was dropped).
    pub file: String,
    /// What was wrong, with the line and column when it was the file's content.
    pub error: AppError,
}

/// A drop that goes to the teacher's review: the dropped files and folders, for it to list.
#[derive(Debug, Clone, Serialize, TS)]
pub struct ReviewDrop {
    /// The dropped files and folders.
    pub items: Vec<Chosen>,
}

/// Calls the macro `$then` with the event table: `$( $const:ident $name:literal: $payload:ty; )*`.
macro_rules! with_events {
    ($then:ident) => {
        $then! {
            OPENED "curvelab://opened": OpenedProject;
            OPEN_FAILED "curvelab://open-failed": OpenFailed;
            REVIEW "curvelab://review": ReviewDrop;
        }
    };
}

macro_rules! table {
    ($($konst:ident $name:literal: $payload:ty;)*) => {
        $(
            #[doc = concat!("`", $name, "`, with a [`", stringify!($payload), "`].")]
            pub const $konst: Event<$payload> = Event::new($name);
        )*

        /// The TypeScript map of every event's name to its payload.
        pub(crate) fn typescript_map(cfg: &Config) -> String {
            let mut out = String::new();
            $(
                out += &format!("  \"{}\": {};\n", $name, <$payload as TS>::name(cfg));
            )*
            out
        }
    };
}

with_events!(table);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_event_is_named_in_the_apps_scheme() {
        for name in [OPENED.name, OPEN_FAILED.name, REVIEW.name] {
            assert!(name.starts_with("curvelab://"), "{name}");
        }
    }
}
