using System;

namespace UnityEngine
{
    // Scripting Reference: AddComponentMenu.
    public sealed partial class AddComponentMenu : Attribute
    {
        public AddComponentMenu(string menuName) { }
        public AddComponentMenu(string menuName, int order) { }
    }
}
