// A stand-in for the few UnityEngine types and members that bindings/unity/Runtime/Unity uses, with
// Unity's documented signatures, so that those files are compiled here too (a check of their syntax
// and names, not of Unity's behaviour; Unity's own assemblies are not available outside Unity).
using System;
namespace UnityEngine {
  public struct Vector3 { public float x, y, z; public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
    public static Vector3 operator +(Vector3 a, Vector3 b) { return a; } }
  public class Object {}
  public class Component : Object { public Transform transform; }
  public class Behaviour : Component {}
  public class MonoBehaviour : Behaviour {}
  public class Transform : Component { public Vector3 position, forward, up;
    public Vector3 InverseTransformPoint(Vector3 p) { return p; } public Vector3 InverseTransformDirection(Vector3 d) { return d; } }
  public class Camera : Behaviour { public static Camera main; public float fieldOfView; public int pixelWidth, pixelHeight;
    public void AddCommandBuffer(Rendering.CameraEvent e, Rendering.CommandBuffer b) {} public void RemoveCommandBuffer(Rendering.CameraEvent e, Rendering.CommandBuffer b) {} }
  public static class GL { public static void IssuePluginEvent(IntPtr f, int id) {} }
  public static class Graphics { public static void ExecuteCommandBuffer(Rendering.CommandBuffer b) {} }
  public static class Time { public static float deltaTime, time; }
  public static class Mathf { public static float Min(float a, float b) { return a; } }
  public static class Debug { public static void Log(object o) {} }
  public class AddComponentMenu : Attribute { public AddComponentMenu(string s) {} }
}
namespace UnityEngine.Rendering {
  public enum CameraEvent { AfterForwardOpaque }
  public class CommandBuffer { public string name; public void Clear() {} public void Release() {}
    public void IssuePluginEventAndData(IntPtr f, int id, IntPtr d) {} }
}
