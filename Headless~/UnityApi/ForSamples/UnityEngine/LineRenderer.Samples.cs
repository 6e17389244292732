namespace UnityEngine
{
    // Scripting Reference: LineRenderer, members only the sample uses (the type is declared in ../../UnityEngine.Display/LineRenderer.cs).
    public partial class LineRenderer
    {
        public float startWidth { get; set; } = 1f;
        public float endWidth { get; set; } = 1f;
        public Color startColor { get; set; } = Color.white;
        public Color endColor { get; set; } = Color.white;
        public bool loop { get; set; }
        public int numCapVertices { get; set; }
        public int numCornerVertices { get; set; }
        public void SetPosition(int index, Vector3 position)
        {
            if (index >= 0 && index < m_PositionCount)
                m_Positions[index] = position;
        }
    }
}
