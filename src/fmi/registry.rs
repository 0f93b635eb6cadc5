//! What the generic layer needs to know of one FMU model to write its files, without its type:
//! [`RegisteredModel`], built by [`entry`]. The list of locogear's own FMUs is not here (this
//! layer names no model): it is [`crate::fmus::all`].

use super::documentation::documentation_html;
use super::hash::guid;
use super::model::FmuModel;
use super::model_description::model_description;

/// Generators of one model's files, without its type.
#[derive(Clone, Copy)]
pub struct RegisteredModel {
    /// Model identifier.
    pub id: &'static str,
    /// modelDescription.xml text.
    pub model_description: fn() -> Result<String, String>,
    /// documentation/index.html text.
    pub documentation: fn() -> Result<String, String>,
    /// The GUID the modelDescription and the binary carry ([`guid`]).
    pub guid: fn() -> String,
}

/// The registry entry of model `M`.
pub(crate) fn entry<M: FmuModel>() -> RegisteredModel {
    RegisteredModel {
        id: M::MODEL_IDENTIFIER,
        model_description: || model_description::<M>().map_err(|e| e.to_string()),
        documentation: || documentation_html::<M>().map_err(|e| e.to_string()),
        guid: guid::<M>,
    }
}
