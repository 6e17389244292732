namespace UnityEngine
{
    // Scripting Reference: LayerMask (implicit conversions to and from int).
    public partial struct LayerMask
    {
        int m_Mask;
        public int value { get => m_Mask; set => m_Mask = value; }
        public static implicit operator int(LayerMask mask) => mask.m_Mask;
        public static implicit operator LayerMask(int intVal) => new LayerMask { m_Mask = intVal };
    }
}
