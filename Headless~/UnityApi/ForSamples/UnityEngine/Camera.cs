namespace UnityEngine
{
    // Scripting Reference: Camera. Twin: Camera.main is the first enabled Camera whose GameObject is named "Main Camera"
    // (the twin has no tags; a scene's main camera carries that name by default).
    public sealed partial class Camera : Behaviour
    {
        public static Camera main
        {
            get
            {
                foreach (GameObject go in UnityTwin.SceneGraph.Objects)
                {
                    Camera camera = go.GetComponent<Camera>();
                    if (camera != null && camera.isActiveAndEnabled && go.name == "Main Camera")
                        return camera;
                }
                return null;
            }
        }
        public bool orthographic { get; set; }
        public float orthographicSize { get; set; } = 5f;
        public Color backgroundColor { get; set; } = new Color(0.19f, 0.30f, 0.47f, 0f);
    }
}
