// The entry points Unity calls. Unity's callbacks carry no user pointer, so the one piece of
// file-scope state is the pointer to the plugin object: made by UnityPluginLoad, deleted by
// UnityPluginUnload. Everything else lives in that object (unity_plugin.h).
#include "unity/unity_abi.h"
#include "unity/unity_entry.h"
#include "unity/unity_plugin.h"

#include <atomic>
#include <new>

namespace sw::unity {

namespace {

std::atomic<UnityPlugin*> g_plugin{nullptr};

void UNITY_INTERFACE_API onDeviceEvent(UnityGfxDeviceEventType type) {
    if (UnityPlugin* p = g_plugin.load()) p->onDeviceEvent(int(type));
}

// Events before UnityPluginLoad or after UnityPluginUnload find no plugin and do nothing.
void UNITY_INTERFACE_API onRenderEvent(int eventId) {
    if (UnityPlugin* p = g_plugin.load()) p->onRenderEvent(eventId, nullptr);
}

void UNITY_INTERFACE_API onRenderEventAndData(int eventId, void* data) {
    if (UnityPlugin* p = g_plugin.load()) p->onRenderEvent(eventId, data);
}

}  // namespace

UnityPlugin* plugin() { return g_plugin.load(); }

}  // namespace sw::unity

extern "C" {

UNITY_INTERFACE_EXPORT void UNITY_INTERFACE_API UnityPluginLoad(IUnityInterfaces* unityInterfaces) {
    using namespace sw::unity;
    if (g_plugin.load()) return;  // loaded already: Unity loads a plugin once
    try {
        // The constructor runs Initialize itself, so nothing is lost before the pointer is published.
        UnityPlugin* p = new UnityPlugin(unityInterfaces, &onDeviceEvent);
        g_plugin.store(p);
    } catch (...) {
        // Out of memory: the plugin stays unloaded and swUnity_* report it.
    }
}

UNITY_INTERFACE_EXPORT void UNITY_INTERFACE_API UnityPluginUnload(void) {
    using namespace sw::unity;
    UnityPlugin* p = g_plugin.exchange(nullptr);
    delete p;
}

UNITY_INTERFACE_EXPORT UnityRenderingEvent UNITY_INTERFACE_API GetRenderEventFunc(void) {
    return &sw::unity::onRenderEvent;
}

UNITY_INTERFACE_EXPORT UnityRenderingEventAndData UNITY_INTERFACE_API GetRenderEventAndDataFunc(void) {
    return &sw::unity::onRenderEventAndData;
}

}  // extern "C"
