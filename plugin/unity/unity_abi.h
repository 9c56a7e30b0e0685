/* The part of Unity's native plugin ABI that sandwater uses, declared from its documented facts
 * (Unity's "Low-level native plug-in interface" manual and the layout of IUnityInterface.h and
 * IUnityGraphics.h that ships with the editor). Unity's own headers are not vendored; every name,
 * value and member order below is part of Unity's stable ABI and never changes.
 *
 * Plain C, usable from C++ (the plugin) and from a host that stands in for Unity (tests/unity).
 */
#ifndef SANDWATER_UNITY_ABI_H
#define SANDWATER_UNITY_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

/* Calling convention and export: __stdcall / dllexport on Windows; on Linux and macOS no calling
 * convention attribute and default visibility. */
#if defined(_WIN32)
#  define UNITY_INTERFACE_API __stdcall
#  define UNITY_INTERFACE_EXPORT __declspec(dllexport)
#else
#  define UNITY_INTERFACE_API
#  define UNITY_INTERFACE_EXPORT __attribute__((visibility("default")))
#endif

/* An interface's identity: two 64-bit halves. */
typedef struct UnityInterfaceGUID {
    unsigned long long high;
    unsigned long long low;
} UnityInterfaceGUID;

/* Every interface is an opaque struct of function pointers; IUnityInterface is the base. */
typedef void IUnityInterface;

/* The registry Unity passes to UnityPluginLoad. Member order is the ABI. */
typedef struct IUnityInterfaces {
    IUnityInterface* (UNITY_INTERFACE_API* GetInterface)(UnityInterfaceGUID guid);
    void (UNITY_INTERFACE_API* RegisterInterface)(UnityInterfaceGUID guid, IUnityInterface* ptr);
    /* The same, with the GUID split in two arguments (for C callers). */
    IUnityInterface* (UNITY_INTERFACE_API* GetInterfaceSplit)(unsigned long long guidHigh, unsigned long long guidLow);
    void (UNITY_INTERFACE_API* RegisterInterfaceSplit)(unsigned long long guidHigh, unsigned long long guidLow,
                                                        IUnityInterface* ptr);
} IUnityInterfaces;

/* The graphics API Unity renders with (values of UnityGfxRenderer; the ones sandwater names). */
typedef enum UnityGfxRenderer {
    kUnityGfxRendererD3D11 = 2,
    kUnityGfxRendererNull = 4,        /* batch mode, no graphics device */
    kUnityGfxRendererOpenGLES20 = 8,
    kUnityGfxRendererOpenGLES30 = 11,
    kUnityGfxRendererMetal = 16,
    kUnityGfxRendererOpenGLCore = 17, /* the one sandwater's gl backend and drawing run under */
    kUnityGfxRendererD3D12 = 18,
    kUnityGfxRendererVulkan = 21
} UnityGfxRenderer;

typedef enum UnityGfxDeviceEventType {
    kUnityGfxDeviceEventInitialize = 0,
    kUnityGfxDeviceEventShutdown = 1,
    kUnityGfxDeviceEventBeforeReset = 2,
    kUnityGfxDeviceEventAfterReset = 3
} UnityGfxDeviceEventType;

typedef void (UNITY_INTERFACE_API* IUnityGraphicsDeviceEventCallback)(UnityGfxDeviceEventType eventType);

/* IUnityGraphics: GUID 0x7CBA0A9CA4DDB544 / 0x8C5AD4926EB17B11. */
#define SW_UNITY_GRAPHICS_GUID_HIGH 0x7CBA0A9CA4DDB544ULL
#define SW_UNITY_GRAPHICS_GUID_LOW 0x8C5AD4926EB17B11ULL
typedef struct IUnityGraphics {
    UnityGfxRenderer (UNITY_INTERFACE_API* GetRenderer)(void); /* thread safe */
    void (UNITY_INTERFACE_API* RegisterDeviceEventCallback)(IUnityGraphicsDeviceEventCallback callback);
    void (UNITY_INTERFACE_API* UnregisterDeviceEventCallback)(IUnityGraphicsDeviceEventCallback callback);
    /* Present only in newer Unity versions (older ones end the struct above): sandwater never calls
     * it, so it runs on both. Its event ids are fixed instead (sandwater_unity.h). */
    int (UNITY_INTERFACE_API* ReserveEventIDRange)(int count);
} IUnityGraphics;

/* What GL.IssuePluginEvent / CommandBuffer.IssuePluginEvent call, and the ...AndData form. */
typedef void (UNITY_INTERFACE_API* UnityRenderingEvent)(int eventId);
typedef void (UNITY_INTERFACE_API* UnityRenderingEventAndData)(int eventId, void* data);

/* The entry points sandwater exports (tests/capi/check_exports.py reads these declarations).
 * Unity calls UnityPluginLoad right after loading the library and UnityPluginUnload before
 * unloading it; C# asks for the two render event functions and passes them to Unity. */
UNITY_INTERFACE_EXPORT void UNITY_INTERFACE_API UnityPluginLoad(IUnityInterfaces* unityInterfaces);
UNITY_INTERFACE_EXPORT void UNITY_INTERFACE_API UnityPluginUnload(void);
UNITY_INTERFACE_EXPORT UnityRenderingEvent UNITY_INTERFACE_API GetRenderEventFunc(void);
UNITY_INTERFACE_EXPORT UnityRenderingEventAndData UNITY_INTERFACE_API GetRenderEventAndDataFunc(void);

#ifdef __cplusplus
}
#endif
#endif /* SANDWATER_UNITY_ABI_H */
