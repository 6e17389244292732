using System;
using System.Collections.Generic;

namespace UnityTwin
{
    /// <summary>
    /// Physics2D's layer collision matrix (every pair collides until Physics2D.IgnoreLayerCollision says otherwise), as Box2D
    /// 2.4.1 filter bits. Box2D lets two fixtures collide when each one's mask has the other's category bit; it has 16 category
    /// bits and Unity 32 layers, so bits go only to the layers in an ignored pair (in ascending layer order): such a layer gets
    /// its own category bit and a mask without the bits of the layers it ignores. Every other layer has all 16 bits in both
    /// category and mask, so it meets any layer whose mask is not empty. More than 16 layers in ignored pairs cannot be
    /// expressed: the twin logs one error and lets the layers beyond the 16th collide with everything.
    /// </summary>
    internal static class LayerMatrix
    {
        const int k_Layers = 32;
        const int k_Bits = 16;
        static readonly uint[] s_Ignored = new uint[k_Layers]; // bit j of s_Ignored[i]: layers i and j do not collide
        static readonly ushort[] s_Category = new ushort[k_Layers];
        static readonly ushort[] s_Mask = new ushort[k_Layers];
        static bool s_Built;

        internal static void Reset()
        {
            Array.Clear(s_Ignored, 0, k_Layers);
            s_Built = false;
        }

        internal static void Check(int layer, string name)
        {
            if (layer < 0 || layer >= k_Layers)
                throw new ArgumentOutOfRangeException(name, layer, "Layer numbers must be in the range 0 to 31.");
        }

        internal static void Set(int layer1, int layer2, bool ignore)
        {
            Check(layer1, nameof(layer1));
            Check(layer2, nameof(layer2));
            if (ignore == IsIgnored(layer1, layer2))
                return;
            if (ignore)
            {
                s_Ignored[layer1] |= 1u << layer2;
                s_Ignored[layer2] |= 1u << layer1;
            }
            else
            {
                s_Ignored[layer1] &= ~(1u << layer2);
                s_Ignored[layer2] &= ~(1u << layer1);
            }
            s_Built = false;
            PhysicsBridge.RefreshFilters(null);
        }

        internal static bool IsIgnored(int layer1, int layer2)
        {
            Check(layer1, nameof(layer1));
            Check(layer2, nameof(layer2));
            return (s_Ignored[layer1] & (1u << layer2)) != 0;
        }

        /// <summary>The Box2D filter of a fixture on <paramref name="layer"/>.</summary>
        internal static void Filter(int layer, out ushort category, out ushort mask)
        {
            if (!s_Built)
                Build();
            category = s_Category[layer & (k_Layers - 1)];
            mask = s_Mask[layer & (k_Layers - 1)];
        }

        static void Build()
        {
            var bit = new int[k_Layers];
            var involved = new List<int>();
            for (int i = 0; i < k_Layers; i++)
            {
                bit[i] = -1;
                if (s_Ignored[i] != 0)
                {
                    if (involved.Count < k_Bits)
                        bit[i] = involved.Count;
                    involved.Add(i);
                }
            }
            if (involved.Count > k_Bits)
                LogCapture.Add(LogKind.Error, $"Twin: {involved.Count} layers are in ignored layer pairs; Box2D 2.4.1's filter has {k_Bits} " +
                    $"category bits, so layers {string.Join(", ", involved.GetRange(k_Bits, involved.Count - k_Bits))} collide with every layer.", null);
            for (int i = 0; i < k_Layers; i++)
            {
                if (bit[i] < 0)
                {
                    s_Category[i] = 0xFFFF;
                    s_Mask[i] = 0xFFFF;
                    continue;
                }
                s_Category[i] = (ushort)(1 << bit[i]);
                int mask = 0xFFFF;
                for (int j = 0; j < k_Layers; j++)
                {
                    if ((s_Ignored[i] & (1u << j)) != 0 && bit[j] >= 0)
                        mask &= ~(1 << bit[j]);
                }
                s_Mask[i] = (ushort)mask;
            }
            s_Built = true;
        }
    }
}
