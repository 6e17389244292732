using System;
using System.Collections;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Reflection;
using UnityEngine;

namespace UnityTwin
{
    /// <summary>
    /// Loads an authored Unity scene (.unity text YAML, see <see cref="UnityYaml"/>) into twin GameObjects, as Unity does when a
    /// scene opens: every object is created and deserialized first, then the active ones are activated (Awake and OnEnable, Start
    /// before the first update). Only the subset the package's sample authors is read: GameObject (class 1), Transform (4),
    /// Camera (20: orthographic and its size), Rigidbody2D (50), BoxCollider2D (61), EdgeCollider2D (68), CapsuleCollider2D (70),
    /// MonoBehaviour (114, any script) and PhysicsMaterial2D assets (62) referenced by guid. AudioListener (81) and the scene-wide
    /// settings documents are skipped; any other class, an unresolved reference or a MonoBehaviour key that is not a serialized
    /// field of its script is an <see cref="InvalidDataException"/> naming the file and line, so a test fails instead of running
    /// a scene other than the one written. A script that implements <see cref="ISerializationCallbackReceiver"/> gets its
    /// <see cref="ISerializationCallbackReceiver.OnAfterDeserialize"/> once its fields are filled, before the scene activates.
    /// </summary>
    public static class SceneLoader
    {
        // Scene-wide settings (OcclusionCulling, Render, Lightmap, NavMesh), the listener and SceneRoots: nothing to build.
        static readonly HashSet<int> s_Skipped = new HashSet<int> { 29, 104, 157, 196, 81, 1660057539 };

        /// <summary>
        /// Loads <paramref name="scenePath"/>. Script guids are resolved through the <c>.cs.meta</c> files under
        /// <paramref name="packageRoot"/> (the script's file name is its class name, as Unity requires) to the MonoBehaviour types
        /// of <paramref name="scriptAssemblies"/>; asset guids through the other <c>.meta</c> files there.
        /// </summary>
        /// <returns>The created GameObjects, in file order.</returns>
        public static List<GameObject> Load(string scenePath, string packageRoot, params Assembly[] scriptAssemblies)
        {
            string source = Path.GetFileName(scenePath);
            List<UnityYaml.Document> documents = UnityYaml.ParseFile(scenePath);
            var guids = UnityYaml.MetaGuids(packageRoot);
            var byId = new Dictionary<long, UnityYaml.Document>();
            foreach (UnityYaml.Document d in documents)
            {
                if (byId.ContainsKey(d.FileId))
                    throw Error(source, d, "fileID " + d.FileId + " is used twice");
                byId.Add(d.FileId, d);
            }
            var context = new Context(source, byId, guids, scriptAssemblies);

            var created = new List<GameObject>();
            var createdFrom = new List<UnityYaml.Document>();
            foreach (UnityYaml.Document d in documents)
            {
                if (d.ClassId != 1)
                    continue;
                var go = new GameObject(d.Body.Text("m_Name") ?? "");
                go.SetActive(false); // nothing wakes before the whole scene is read
                go.layer = (int)Number(context, d, d.Body, "m_Layer", 0f);
                context.Objects[d.FileId] = go;
                context.Objects[Reference(context, d, ((UnityYaml.Sequence)d.Body["m_Component"]).Items[0], "component")] = go.transform;
                created.Add(go);
                createdFrom.Add(d);
            }
            foreach (UnityYaml.Document d in documents)
            {
                if (d.ClassId == 4)
                    ReadTransform(context, d);
            }
            foreach (UnityYaml.Document d in documents)
            {
                if (d.ClassId == 4)
                    Parent(context, d);
            }
            foreach (UnityYaml.Document d in documents)
            {
                if (d.ClassId == 1)
                    AddComponents(context, d);
            }
            foreach (UnityYaml.Document d in documents)
            {
                if (d.ClassId == 114)
                    Deserialize(context, d);
            }
            for (int i = 0; i < created.Count; i++)
            {
                if (createdFrom[i].Body.Text("m_IsActive") != "0")
                    created[i].SetActive(true);
            }
            return created;
        }

        sealed class Context
        {
            public readonly string Source;
            public readonly Dictionary<long, UnityYaml.Document> Documents;
            public readonly Dictionary<string, string> Guids;
            public readonly Assembly[] Assemblies;
            public readonly Dictionary<long, object> Objects = new Dictionary<long, object>();
            public readonly Dictionary<string, object> Assets = new Dictionary<string, object>();

            public Context(string source, Dictionary<long, UnityYaml.Document> documents, Dictionary<string, string> guids, Assembly[] assemblies)
            {
                Source = source;
                Documents = documents;
                Guids = guids;
                Assemblies = assemblies;
            }
        }

        static void ReadTransform(Context c, UnityYaml.Document d)
        {
            Transform t = (Resolve(c, d, d.Body["m_GameObject"], typeof(GameObject)) as GameObject)?.transform;
            if (t == null || !c.Objects.TryGetValue(d.FileId, out object listed) || !ReferenceEquals(listed, t))
                throw Error(c.Source, d, "a Transform must be its GameObject's first component");
            t.m_LocalPosition = (Vector3)Value(c, d, d.Body["m_LocalPosition"], typeof(Vector3));
            UnityYaml.Map r = d.Body["m_LocalRotation"] as UnityYaml.Map ?? throw Error(c.Source, d, "m_LocalRotation is missing");
            t.m_LocalRotation = new Quaternion(Float(c, d, r, "x"), Float(c, d, r, "y"), Float(c, d, r, "z"), Float(c, d, r, "w"));
            t.m_LocalScale = (Vector3)Value(c, d, d.Body["m_LocalScale"], typeof(Vector3));
            t.Changed();
        }

        // Children in the parent's m_Children order; a child's m_Father must name the parent that lists it.
        static void Parent(Context c, UnityYaml.Document d)
        {
            var parent = (Transform)c.Objects[d.FileId];
            if (d.Body["m_Children"] is UnityYaml.Sequence children)
            {
                foreach (UnityYaml.Node node in children.Items)
                {
                    long id = Reference(c, d, node, null);
                    if (!c.Documents.TryGetValue(id, out UnityYaml.Document child) || child.ClassId != 4)
                        throw Error(c.Source, d, "m_Children lists " + id + ", which is not a Transform of this file");
                    if (Reference(c, child, child.Body["m_Father"], null) != d.FileId)
                        throw Error(c.Source, child, "m_Father does not name the Transform that lists it as a child");
                    ((Transform)c.Objects[id]).SetParent(parent, false);
                }
            }
            long father = Reference(c, d, d.Body["m_Father"], null);
            if (father != 0 && !(c.Documents.TryGetValue(father, out UnityYaml.Document f) && f.Body["m_Children"] is UnityYaml.Sequence list
                && list.Items.Exists(n => Reference(c, f, n, null) == d.FileId)))
                throw Error(c.Source, d, "m_Father " + father + " does not list this Transform in its m_Children");
        }

        static void AddComponents(Context c, UnityYaml.Document d)
        {
            var go = (GameObject)c.Objects[d.FileId];
            List<UnityYaml.Node> items = ((UnityYaml.Sequence)d.Body["m_Component"]).Items;
            for (int i = 1; i < items.Count; i++)
            {
                long id = Reference(c, d, items[i], "component");
                if (!c.Documents.TryGetValue(id, out UnityYaml.Document component))
                    throw Error(c.Source, d, "component " + id + " is not in this file");
                if (Reference(c, component, component.Body["m_GameObject"], null) != d.FileId)
                    throw Error(c.Source, component, "m_GameObject does not name the GameObject that lists it");
                object made = AddComponent(c, go, component);
                if (made != null)
                    c.Objects[id] = made;
            }
        }

        static object AddComponent(Context c, GameObject go, UnityYaml.Document d)
        {
            UnityYaml.Map b = d.Body;
            switch (d.ClassId)
            {
                case 20:
                    Camera camera = go.AddComponent<Camera>();
                    camera.orthographic = b.Text("orthographic") == "1";
                    camera.orthographicSize = Number(c, d, b, "orthographic size", 5f);
                    return camera;
                case 50:
                    Rigidbody2D body = go.AddComponent<Rigidbody2D>();
                    body.bodyType = (RigidbodyType2D)(int)Number(c, d, b, "m_BodyType", 0f);
                    body.gravityScale = Number(c, d, b, "m_GravityScale", 1f);
                    body.constraints = (RigidbodyConstraints2D)(int)Number(c, d, b, "m_Constraints", 0f);
                    body.interpolation = (RigidbodyInterpolation2D)(int)Number(c, d, b, "m_Interpolate", 0f);
                    return body;
                case 61:
                    BoxCollider2D box = go.AddComponent<BoxCollider2D>();
                    Collider(c, d, box);
                    box.size = (Vector2)Value(c, d, b["m_Size"], typeof(Vector2));
                    return box;
                case 68:
                    EdgeCollider2D edge = go.AddComponent<EdgeCollider2D>();
                    Collider(c, d, edge);
                    edge.points = (Vector2[])Value(c, d, b["m_Points"], typeof(Vector2[]));
                    return edge;
                case 70:
                    CapsuleCollider2D capsule = go.AddComponent<CapsuleCollider2D>();
                    Collider(c, d, capsule);
                    capsule.size = (Vector2)Value(c, d, b["m_Size"], typeof(Vector2));
                    capsule.direction = (CapsuleDirection2D)(int)Number(c, d, b, "m_Direction", 0f);
                    return capsule;
                case 114:
                    Type type = ScriptType(c, d);
                    var behaviour = (MonoBehaviour)go.AddComponent(type);
                    behaviour.enabled = b.Text("m_Enabled") != "0";
                    return behaviour;
                default:
                    if (s_Skipped.Contains(d.ClassId))
                        return null;
                    throw Error(c.Source, d, "class " + d.ClassId + " (" + d.TypeName + ") is outside what the twin's scene loader reads");
            }
        }

        static void Collider(Context c, UnityYaml.Document d, Collider2D collider)
        {
            collider.enabled = d.Body.Text("m_Enabled") != "0";
            collider.isTrigger = d.Body.Text("m_IsTrigger") == "1";
            collider.usedByEffector = d.Body.Text("m_UsedByEffector") == "1";
            if (d.Body["m_Offset"] != null)
                collider.offset = (Vector2)Value(c, d, d.Body["m_Offset"], typeof(Vector2));
            if (d.Body["m_Material"] != null)
                collider.sharedMaterial = (PhysicsMaterial2D)Resolve(c, d, d.Body["m_Material"], typeof(PhysicsMaterial2D));
        }

        static Type ScriptType(Context c, UnityYaml.Document d)
        {
            string guid = (d.Body["m_Script"] as UnityYaml.Map)?.Text("guid");
            if (guid == null || !c.Guids.TryGetValue(guid, out string path) || !path.EndsWith(".cs", StringComparison.Ordinal))
                throw Error(c.Source, d, "m_Script's guid " + guid + " is not the guid of a script's .meta");
            string name = Path.GetFileNameWithoutExtension(path);
            foreach (Assembly assembly in c.Assemblies)
            {
                foreach (Type type in assembly.GetTypes())
                {
                    if (type.Name == name && typeof(MonoBehaviour).IsAssignableFrom(type) && !type.IsAbstract)
                        return type;
                }
            }
            throw Error(c.Source, d, "no MonoBehaviour named " + name + " (script " + path + ") in the given assemblies");
        }

        // Every script key onto its serialized field, as Unity's serializer would: public or [SerializeField], not static. Then,
        // as Unity does once it has written an object's fields (and before any Awake), the script's
        // ISerializationCallbackReceiver.OnAfterDeserialize. Nested [Serializable] values get no callback here.
        static void Deserialize(Context c, UnityYaml.Document d)
        {
            object target = c.Objects[d.FileId];
            foreach (KeyValuePair<string, UnityYaml.Node> e in d.Body.Entries)
            {
                if (!UnityYaml.IsMonoBehaviourHeader(e.Key))
                    SetField(c, d, target, e.Key, e.Value);
            }
            (target as ISerializationCallbackReceiver)?.OnAfterDeserialize();
        }

        static void SetField(Context c, UnityYaml.Document d, object target, string key, UnityYaml.Node node)
        {
            FieldInfo field = SerializedField(target.GetType(), key)
                ?? throw Error(c.Source, node, "'" + key + "' is not a serialized field of " + target.GetType().Name);
            field.SetValue(target, Value(c, d, node, field.FieldType, field.GetValue(target)));
        }

        /// <summary>The field Unity would serialize under <paramref name="name"/> in <paramref name="type"/> (or a base type), or null.</summary>
        public static FieldInfo SerializedField(Type type, string name)
        {
            for (Type t = type; t != null && t != typeof(MonoBehaviour) && t != typeof(object); t = t.BaseType)
            {
                FieldInfo field = t.GetField(name, BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly);
                if (field != null && (field.IsPublic || field.IsDefined(typeof(SerializeField), false)) && !field.IsInitOnly)
                    return field;
            }
            return null;
        }

        static object Value(Context c, UnityYaml.Document d, UnityYaml.Node node, Type type, object current = null)
        {
            if (node == null)
                throw Error(c.Source, d, "a value of type " + type.Name + " is missing");
            if (typeof(UnityEngine.Object).IsAssignableFrom(type))
                return Resolve(c, d, node, type);
            if (node is UnityYaml.Scalar scalar)
                return ScalarValue(c, scalar, type);
            if (type == typeof(Vector2) || type == typeof(Vector3) || type == typeof(Color))
            {
                var map = (UnityYaml.Map)node;
                if (type == typeof(Vector2))
                    return new Vector2(Float(c, d, map, "x"), Float(c, d, map, "y"));
                if (type == typeof(Vector3))
                    return new Vector3(Float(c, d, map, "x"), Float(c, d, map, "y"), Float(c, d, map, "z"));
                return new Color(Float(c, d, map, "r"), Float(c, d, map, "g"), Float(c, d, map, "b"), Float(c, d, map, "a"));
            }
            if (type == typeof(LayerMask))
            {
                string bits = ((UnityYaml.Map)node).Text("m_Bits");
                if (!uint.TryParse(bits, NumberStyles.None, CultureInfo.InvariantCulture, out uint mask))
                    throw Error(c.Source, node, "a LayerMask needs m_Bits, an unsigned 32-bit number");
                return (LayerMask)unchecked((int)mask);
            }
            if (node is UnityYaml.Sequence sequence)
                return List(c, d, sequence, type);
            if (node is UnityYaml.Map fields && (type.IsValueType || type.IsDefined(typeof(SerializableAttribute), false)))
            {
                object value = current ?? Activator.CreateInstance(type, true);
                foreach (KeyValuePair<string, UnityYaml.Node> e in fields.Entries)
                    SetField(c, d, value, e.Key, e.Value);
                return value;
            }
            throw Error(c.Source, node, "cannot read a " + type.Name + " from this value");
        }

        static object List(Context c, UnityYaml.Document d, UnityYaml.Sequence sequence, Type type)
        {
            Type element = type.IsArray ? type.GetElementType() : type.IsGenericType ? type.GetGenericArguments()[0] : null;
            if (element == null)
                throw Error(c.Source, sequence, "a list cannot be read into a " + type.Name);
            var items = (IList)Activator.CreateInstance(typeof(List<>).MakeGenericType(element));
            foreach (UnityYaml.Node item in sequence.Items)
                items.Add(Value(c, d, item, element));
            if (!type.IsArray)
                return items;
            Array array = Array.CreateInstance(element, items.Count);
            items.CopyTo(array, 0);
            return array;
        }

        static object ScalarValue(Context c, UnityYaml.Scalar scalar, Type type)
        {
            string text = scalar.Value;
            if (type == typeof(string))
                return text;
            if (!double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double number))
                throw Error(c.Source, scalar, "'" + text + "' is not a number for a " + type.Name);
            if (type == typeof(bool))
                return number != 0.0;
            if (type.IsEnum)
                return Enum.ToObject(type, (long)number);
            if (type == typeof(float))
                return (float)number;
            if (type == typeof(double))
                return number;
            if (type == typeof(int))
                return (int)number;
            if (type == typeof(long))
                return (long)number;
            throw Error(c.Source, scalar, "cannot read a " + type.Name + " from a scalar");
        }

        // A {fileID: …} to an object of this file (0 = null) or, with a guid, to an asset (a PhysicsMaterial2D here).
        static object Resolve(Context c, UnityYaml.Document d, UnityYaml.Node node, Type type)
        {
            var map = node as UnityYaml.Map ?? throw Error(c.Source, node ?? (UnityYaml.Node)d.Body, "an object reference {fileID: …} is expected");
            string guid = map.Text("guid");
            long id = Reference(c, d, map, null);
            object found;
            if (guid != null)
                found = Asset(c, map, guid, id);
            else if (id == 0)
                return null;
            else if (!c.Objects.TryGetValue(id, out found))
                throw Error(c.Source, map, "fileID " + id + " names nothing this file creates");
            if (found is GameObject go && type != typeof(GameObject) && typeof(Component).IsAssignableFrom(type))
                throw Error(c.Source, map, "fileID " + id + " is a GameObject, not a " + type.Name);
            if (!type.IsInstanceOfType(found))
                throw Error(c.Source, map, "fileID " + id + " is a " + found.GetType().Name + ", not a " + type.Name);
            return found;
        }

        static object Asset(Context c, UnityYaml.Map reference, string guid, long id)
        {
            if (c.Assets.TryGetValue(guid + ":" + id, out object cached))
                return cached;
            if (!c.Guids.TryGetValue(guid, out string path))
                throw Error(c.Source, reference, "guid " + guid + " is not the guid of any .meta under the package");
            UnityYaml.Document asset = UnityYaml.ParseFile(path).Find(x => x.FileId == id)
                ?? throw Error(c.Source, reference, Path.GetFileName(path) + " has no object with fileID " + id);
            if (asset.ClassId != 62)
                throw Error(c.Source, reference, "asset class " + asset.ClassId + " is outside what the twin's scene loader reads");
            var material = new PhysicsMaterial2D(asset.Body.Text("m_Name") ?? "")
            {
                friction = Number(c, asset, asset.Body, "friction", 0.4f),
                bounciness = Number(c, asset, asset.Body, "bounciness", 0f),
            };
            c.Assets[guid + ":" + id] = material;
            return material;
        }

        static long Reference(Context c, UnityYaml.Document d, UnityYaml.Node node, string wrapper)
        {
            if (wrapper != null)
                node = (node as UnityYaml.Map)?[wrapper];
            string text = (node as UnityYaml.Map)?.Text("fileID");
            if (text == null || !long.TryParse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out long id))
                throw Error(c.Source, node ?? (UnityYaml.Node)d.Body, "an object reference {fileID: …} is expected");
            return id;
        }

        static float Number(Context c, UnityYaml.Document d, UnityYaml.Map map, string key, float fallback)
        {
            if (map[key] == null)
                return fallback;
            float value = (map[key] as UnityYaml.Scalar)?.AsFloat ?? float.NaN;
            if (float.IsNaN(value))
                throw Error(c.Source, map[key], key + " is not a number");
            return value;
        }

        static float Float(Context c, UnityYaml.Document d, UnityYaml.Map map, string key)
        {
            if (map[key] == null)
                throw Error(c.Source, map, key + " is missing");
            return Number(c, d, map, key, 0f);
        }

        static InvalidDataException Error(string source, UnityYaml.Document d, string message) =>
            new InvalidDataException(source + ":" + d.Line + ": " + message);

        static InvalidDataException Error(string source, UnityYaml.Node node, string message) =>
            new InvalidDataException(source + ":" + node.Line + ": " + message);
    }
}
