// A stand-in for the few UnityEngine types and members that bindings/unity/Runtime/Unity and the
// samples use, with Unity's documented signatures, so that those files are compiled and tested here
// (Unity's own assemblies are not available outside Unity). Where the tests look at what a component
// did, the stand-in records it (a camera's command buffers, a command buffer's plugin events) or
// computes it as Unity documents (Matrix4x4); Unity's read-only settings are fields the tests set.
// The data draw's part: GraphicsBuffer keeps what SetData put in it and checks it fits as Unity does;
// Material records its properties by name; Graphics.DrawProcedural records each call with the
// material's properties as they were then; AddComponent and enabled call OnEnable/OnDisable as Unity.
using System;
using System.Collections.Generic;
using System.Reflection;
using System.Runtime.InteropServices;
namespace UnityEngine {
  public struct Vector3 { public float x, y, z; public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
    public static Vector3 operator +(Vector3 a, Vector3 b) { return new Vector3(a.x + b.x, a.y + b.y, a.z + b.z); }
    public static Vector3 operator -(Vector3 a, Vector3 b) { return new Vector3(a.x - b.x, a.y - b.y, a.z - b.z); }
    public static Vector3 operator *(Vector3 a, float d) { return new Vector3(a.x * d, a.y * d, a.z * d); } }
  public struct Vector4 { public float x, y, z, w; public Vector4(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; } }
  public struct Bounds { public Vector3 center, size;
    public Bounds(Vector3 center, Vector3 size) { this.center = center; this.size = size; }
    public Vector3 extents { get { return size * 0.5f; } }
    public Vector3 min { get { return center - extents; } }
    public Vector3 max { get { return center + extents; } } }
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
    public Vector3 MultiplyPoint3x4(Vector3 p) {
      return new Vector3(m00 * p.x + m01 * p.y + m02 * p.z + m03, m10 * p.x + m11 * p.y + m12 * p.z + m13,
                         m20 * p.x + m21 * p.y + m22 * p.z + m23); }
  }
  public enum ColorSpace { Uninitialized = -1, Gamma = 0, Linear = 1 }
  public enum HideFlags { None = 0, DontSave = 52, HideAndDontSave = 61 }  // Unity's values
  public class Object { public string name; public HideFlags hideFlags;
    public static readonly List<Object> destroyed = new List<Object>();  // Destroy's calls, in order
    public static void Destroy(Object obj) { if (obj != null) destroyed.Add(obj); } }
  public class GameObject : Object { public int layer; public Transform transform = new Transform();
    readonly List<Component> components = new List<Component>();
    // As Unity: the component's Awake and OnEnable run inside AddComponent.
    public T AddComponent<T>() where T : Component {
      T c = Activator.CreateInstance<T>(); c.gameObject = this; c.transform = transform; components.Add(c);
      Component.Call(c, "Awake"); Component.Call(c, "OnEnable"); return c; }
    public T GetComponent<T>() { foreach (Component c in components) if (c is T) return (T)(object)c; return default(T); } }
  public class Component : Object { public Transform transform; public GameObject gameObject;
    public T GetComponent<T>() { return gameObject != null ? gameObject.GetComponent<T>() : default(T); }
    internal static void Call(object o, string message) {
      MethodInfo m = o.GetType().GetMethod(message, BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic, null, Type.EmptyTypes, null);
      if (m != null) m.Invoke(o, null); } }
  // enabled: setting it calls OnEnable or OnDisable as Unity does.
  public class Behaviour : Component { bool on = true;
    public bool enabled { get { return on; } set { if (on == value) return; on = value; Call(this, value ? "OnEnable" : "OnDisable"); } } }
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
  public enum MeshTopology { Triangles = 0, Quads = 2, Lines = 3, LineStrip = 4, Points = 5 }  // Unity's values
  public class Shader : Object {
    public static readonly HashSet<string> missing = new HashSet<string>();  // names Find does not find
    static readonly List<string> ids = new List<string>();
    public static Shader Find(string name) { return missing.Contains(name) ? null : new Shader { name = name }; }
    public static int PropertyToID(string name) { int i = ids.IndexOf(name); if (i < 0) { ids.Add(name); i = ids.Count - 1; } return i + 1; }
    public static string NameOfID(int id) { return ids[id - 1]; } }  // the stand-in's own, for the records
  public class Material : Object { public Shader shader; public int renderQueue = -1;
    public readonly Dictionary<string, object> properties = new Dictionary<string, object>();
    public Material(Shader shader) { if (shader == null) throw new ArgumentNullException("shader"); this.shader = shader; }
    public void SetBuffer(int nameID, GraphicsBuffer value) { properties[Shader.NameOfID(nameID)] = value; }
    public void SetMatrix(int nameID, Matrix4x4 value) { properties[Shader.NameOfID(nameID)] = value; }
    public void SetFloat(int nameID, float value) { properties[Shader.NameOfID(nameID)] = value; }
    public void SetVector(int nameID, Vector4 value) { properties[Shader.NameOfID(nameID)] = value; } }
  public class MaterialPropertyBlock {}
  // Unity's checks on the arguments (count and stride, SetData's range); what was set kept in `contents`.
  public sealed class GraphicsBuffer : IDisposable {
    [Flags] public enum Target { Vertex = 1, Index = 2, CopySource = 4, CopyDestination = 8, Structured = 16, Raw = 32,
                                 Append = 64, Counter = 128, IndirectArguments = 256, Constant = 512 }  // Unity's values
    public static readonly List<GraphicsBuffer> created = new List<GraphicsBuffer>();
    public readonly Target target; readonly int size, elementStride;
    public Array contents; public int setDataCalls; public bool released;
    public GraphicsBuffer(Target target, int count, int stride) {
      if (count <= 0) throw new ArgumentException("Attempting to create a zero length graphics buffer", "count");
      if (stride <= 0 || stride % 4 != 0 || stride > 2048) throw new ArgumentException("Graphics buffer stride must be a multiple of 4, at most 2048", "stride");
      this.target = target; size = count; elementStride = stride; created.Add(this); }
    public int count { get { return size; } }
    public int stride { get { return elementStride; } }
    public bool IsValid() { return !released; }
    public void SetData(Array data, int managedBufferStartIndex, int graphicsBufferStartIndex, int count) {
      if (released) throw new InvalidOperationException("SetData on a released graphics buffer");
      int element = Marshal.SizeOf(data.GetType().GetElementType());
      if (managedBufferStartIndex < 0 || graphicsBufferStartIndex < 0 || count < 0 || managedBufferStartIndex + count > data.Length ||
          (long)(graphicsBufferStartIndex + count) * element > (long)size * elementStride)
        throw new ArgumentOutOfRangeException("count", "Bad indices/count arguments (managedBufferStartIndex:" + managedBufferStartIndex +
                                              " graphicsBufferStartIndex:" + graphicsBufferStartIndex + " count:" + count + ")");
      if (contents == null || contents.GetType().GetElementType() != data.GetType().GetElementType())
        contents = Array.CreateInstance(data.GetType().GetElementType(), (int)((long)size * elementStride / element));
      Array.Copy(data, managedBufferStartIndex, contents, graphicsBufferStartIndex, count);
      ++setDataCalls; }
    public void Release() { released = true; }
    public void Dispose() { Release(); } }
  public sealed class ProceduralDraw { public Material material; public string shader; public Bounds bounds; public MeshTopology topology;
    public int vertexCount, instanceCount, layer; public Camera camera; public MaterialPropertyBlock block;
    public Rendering.ShadowCastingMode castShadows; public bool receiveShadows; public Dictionary<string, object> properties; }
  public static class Graphics { public static void ExecuteCommandBuffer(Rendering.CommandBuffer b) {}
    public static readonly List<ProceduralDraw> procedural = new List<ProceduralDraw>();
    public static void DrawProcedural(Material material, Bounds bounds, MeshTopology topology, int vertexCount, int instanceCount = 1,
                                      Camera camera = null, MaterialPropertyBlock properties = null,
                                      Rendering.ShadowCastingMode castShadows = Rendering.ShadowCastingMode.On, bool receiveShadows = true,
                                      int layer = 0) {
      if (material == null) throw new ArgumentNullException("material");
      procedural.Add(new ProceduralDraw { material = material, shader = material.shader.name, bounds = bounds, topology = topology,
        vertexCount = vertexCount, instanceCount = instanceCount, camera = camera, block = properties, castShadows = castShadows,
        receiveShadows = receiveShadows, layer = layer, properties = new Dictionary<string, object>(material.properties) }); } }
  // The stand-in is OpenGL Core unless a test says otherwise.
  public static class SystemInfo { public static bool usesReversedZBuffer;
    public static Rendering.GraphicsDeviceType graphicsDeviceType = Rendering.GraphicsDeviceType.OpenGLCore; }
  public static class QualitySettings { public static ColorSpace activeColorSpace = ColorSpace.Gamma; }
  public static class Time { public static float deltaTime, time; public static int frameCount; }
  public static class Mathf { public static float Min(float a, float b) { return a < b ? a : b; } }
  public static class Debug { public static void Log(object o) {}
    public static readonly List<string> warnings = new List<string>();
    public static void LogWarning(object o) { warnings.Add(o.ToString()); } }
  public class AddComponentMenu : Attribute { public AddComponentMenu(string s) {} }
  [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)]
  public class RequireComponent : Attribute { public RequireComponent(Type t) {} }
}
namespace UnityEngine.Rendering {
  public enum CameraEvent { BeforeForwardOpaque = 10, AfterForwardOpaque = 11 }  // Unity's values
  public enum ShadowCastingMode { Off = 0, On = 1, TwoSided = 2, ShadowsOnly = 3 }  // Unity's values
  public enum GraphicsDeviceType { Direct3D11 = 2, Null = 4, OpenGLES3 = 11, Metal = 16, OpenGLCore = 17, Direct3D12 = 18,
                                   Vulkan = 21 }  // Unity's values (those the tests name)
  public struct PluginEvent { public IntPtr callback; public int eventId; public IntPtr data; }
  public class CommandBuffer { public string name; public readonly List<PluginEvent> pluginEvents = new List<PluginEvent>();
    public bool released; public void Clear() { pluginEvents.Clear(); } public void Release() { released = true; pluginEvents.Clear(); }
    public void IssuePluginEventAndData(IntPtr f, int id, IntPtr d) { pluginEvents.Add(new PluginEvent { callback = f, eventId = id, data = d }); } }
}
