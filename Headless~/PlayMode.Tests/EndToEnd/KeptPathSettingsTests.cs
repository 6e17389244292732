using System;
using System.Reflection;
using NUnit.Framework;
using UnityEngine;

namespace Touchdown.Tests.Headless
{
    /// <summary>
    /// Which serialized settings shape the path: an inspector edit (OnValidate) keeps LastPath only when none of them changed,
    /// and the comparison must cover every field of PredictorSettings but UpdateMode and ImminentLeadTime, including fields
    /// added later (this test walks them all by reflection).
    /// </summary>
    public sealed class KeptPathSettingsTests
    {
        static readonly string[] s_NotShapingThePath = { "UpdateMode", "ImminentLeadTime" };

        static bool SamePath(PredictorSettings a, PredictorSettings b)
        {
            MethodInfo method = typeof(LandingPredictor).GetMethod("SamePath", BindingFlags.Static | BindingFlags.NonPublic);
            return (bool)method.Invoke(null, new object[] { a, b });
        }

        // The same field with another value of its type.
        static object Other(object value)
        {
            switch (value)
            {
                case float f: return f + 1f;
                case int i: return i + 1;
                case bool b: return !b;
                case Vector2 v: return new Vector2(v.x + 1f, v.y + 1f);
                case LayerMask mask: return (LayerMask)(mask.value ^ 1);
                case Enum e: return Enum.ToObject(e.GetType(), Convert.ToInt32(e) + 1);
                default: throw new NotSupportedException($"a settings field of type {value.GetType()}: teach this test (and SamePath) about it");
            }
        }

        [Test]
        public void SamePath_EveryFieldButUpdateModeAndLeadTime_ShapesThePath()
        {
            FieldInfo[] fields = typeof(PredictorSettings).GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic);
            Assert.That(fields.Length, Is.GreaterThan(s_NotShapingThePath.Length));
            foreach (FieldInfo field in fields)
            {
                object baseline = PredictorSettings.Default;
                object changed = PredictorSettings.Default;
                field.SetValue(changed, Other(field.GetValue(baseline)));
                bool shapes = Array.IndexOf(s_NotShapingThePath, field.Name) < 0;
                Assert.That(SamePath((PredictorSettings)baseline, (PredictorSettings)changed), Is.EqualTo(!shapes), field.Name);
            }
        }
    }
}
