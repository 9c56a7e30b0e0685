// A stand-in for the few UnityEngine types and members that bindings/unity/Runtime/Unity and the
// samples use, with Unity's documented signatures, so that those files are compiled and tested here
// (Unity's own assemblies are not available outside Unity). Where the tests look at what a component
// did, the stand-in records it (a camera's command buffers, a command buffer's plugin events) or
// computes it as Unity documents (Matrix4x4); Unity's read-only settings are fields the tests set.
using System;
using System.Collections.Generic;
namespace UnityEngine {
  public struct Vector3 { public float x, y, z; public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
    public static Vector3 operator +(Vector3 a, Vector3 b) { return new Vector3(a.x + b.x, a.y + b.y, a.z + b.z); } }
  // Column-major storage as Unity's (m<row><column>); this[row, column]; this[i] is column-major.
  public struct Matrix4x4 {
    public float m00, m10, m20, m30, m01, m11, m21, m31, m02, m12, m22, m32, m03, m13, m23, m33;
    public float this[int row, int column] { get { return this[row + column * 4]; } set { this[row + column * 4] = value; } }
    public float this[int index] {
      get { switch (index) { case 0: return m00; case 1: return m10; case 2: return m20; case 3: return m30;
                             case 4: return m01; case 5: return m11; case 6: return m21; case 7: return m31;
                             case 8: return m02; case 9: return m12; case 10: return m22; case 11: return m32;
                             case 12: return m03; case 13: return m13; case 14: return m23; case 15: return m33;
                             default: throw new IndexOutOfRangeException("Invalid matrix index!"); } }
      set { switch (index) { case 0: m00 = value; break; case 1: m10 = value; break; case 2: m20 = value; break; case 3: m30 = value; break;
                             case 4: m01 = value; break; case 5: m11 = value; break; case 6: m21 = value; break; case 7: m31 = value; break;
                             case 8: m02 = value; break; case 9: m12 = value; break; case 10: m22 = value; break; case 11: m32 = value; break;
                             case 12: m03 = value; break; case 13: m13 = value; break; case 14: m23 = value; break; case 15: m33 = value; break;
                             default: throw new IndexOutOfRangeException("Invalid matrix index!"); } } }
    public static Matrix4x4 operator *(Matrix4x4 a, Matrix4x4 b) {
      var p = new Matrix4x4();
      for (int r = 0; r < 4; ++r) for (int c = 0; c < 4; ++c) { float s = 0f; for (int k = 0; k < 4; ++k) s += a[r, k] * b[k, c]; p[r, c] = s; }
      return p; }
    public static Matrix4x4 identity { get { return Scale(new Vector3(1f, 1f, 1f)); } }
    public static Matrix4x4 Scale(Vector3 v) { var m = new Matrix4x4(); m.m00 = v.x; m.m11 = v.y; m.m22 = v.z; m.m33 = 1f; return m; }
  }
  public enum ColorSpace { Uninitialized = -1, Gamma = 0, Linear = 1 }
  public class Object {}
  public class Component : Object { public Transform transform; public T GetComponent<T>() { return default(T); } }
  public class Behaviour : Component {}
  public class MonoBehaviour : Behaviour {}
  public class Transform : Component { public Vector3 position, forward, up; public Matrix4x4 localToWorldMatrix = Matrix4x4.identity;
    public Vector3 InverseTransformPoint(Vector3 p) { return p; } public Vector3 InverseTransformDirection(Vector3 d) { return d; } }
  public class Camera : Behaviour {
    public delegate void CameraCallback(Camera cam);
    public static CameraCallback onPreRender;
    public static Camera main; public float fieldOfView; public int pixelWidth, pixelHeight;
    public Matrix4x4 worldToCameraMatrix = Matrix4x4.identity, projectionMatrix = Matrix4x4.identity;
    readonly Dictionary<Rendering.CameraEvent, List<Rendering.CommandBuffer>> buffers = new Dictionary<Rendering.CameraEvent, List<Rendering.CommandBuffer>>();
    public void AddCommandBuffer(Rendering.CameraEvent e, Rendering.CommandBuffer b) {
      if (!buffers.ContainsKey(e)) buffers[e] = new List<Rendering.CommandBuffer>(); buffers[e].Add(b); }
    public void RemoveCommandBuffer(Rendering.CameraEvent e, Rendering.CommandBuffer b) { if (buffers.ContainsKey(e)) buffers[e].Remove(b); }
    public Rendering.CommandBuffer[] GetCommandBuffers(Rendering.CameraEvent e) {
      return buffers.ContainsKey(e) ? buffers[e].ToArray() : new Rendering.CommandBuffer[0]; }
    public int commandBufferCount { get { int n = 0; foreach (var l in buffers.Values) n += l.Count; return n; } }
  }
  // Under OpenGL GetGPUProjectionMatrix changes nothing; the stand-in is that platform.
  public static class GL { public static void IssuePluginEvent(IntPtr f, int id) {}
    public static Matrix4x4 GetGPUProjectionMatrix(Matrix4x4 proj, bool renderIntoTexture) { return proj; } }
  public static class Graphics { public static void ExecuteCommandBuffer(Rendering.CommandBuffer b) {} }
  public static class SystemInfo { public static bool usesReversedZBuffer; }
  public static class QualitySettings { public static ColorSpace activeColorSpace = ColorSpace.Gamma; }
  public static class Time { public static float deltaTime, time; public static int frameCount; }
  public static class Mathf { public static float Min(float a, float b) { return a < b ? a : b; } }
  public static class Debug { public static void Log(object o) {} }
  public class AddComponentMenu : Attribute { public AddComponentMenu(string s) {} }
  [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)]
  public class RequireComponent : Attribute { public RequireComponent(Type t) {} }
}
namespace UnityEngine.Rendering {
  public enum CameraEvent { BeforeForwardOpaque = 10, AfterForwardOpaque = 11 }  // Unity's values
  public struct PluginEvent { public IntPtr callback; public int eventId; public IntPtr data; }
  public class CommandBuffer { public string name; public readonly List<PluginEvent> pluginEvents = new List<PluginEvent>();
    public bool released; public void Clear() { pluginEvents.Clear(); } public void Release() { released = true; pluginEvents.Clear(); }
    public void IssuePluginEventAndData(IntPtr f, int id, IntPtr d) { pluginEvents.Add(new PluginEvent { callback = f, eventId = id, data = d }); } }
}
