// The plugin object for the C ABI layer (capi/src/sandwater_unity_capi.cpp).
#pragma once

namespace sw::unity {

class UnityPlugin;

/// The plugin made by UnityPluginLoad, or null before it and after UnityPluginUnload.
UnityPlugin* plugin();

}  // namespace sw::unity
